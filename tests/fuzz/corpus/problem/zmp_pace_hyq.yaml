# HyQ pace, 16 steps (8 lateral pairs, 0.05 s four-foot transitions), 1 m; Thesis Table 4.1.
name: zmp_pace_hyq
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 3.2
goal:
  base: {pos: [1, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.2, 0.3, 0.4, 0.3, 0.4, 0.3, 0.4, 0.3, 0.6]}
    RF: {contact_at_start: true, durations: [0.55, 0.3, 0.4, 0.3, 0.4, 0.3, 0.4, 0.3, 0.25]}
    LH: {contact_at_start: true, durations: [0.2, 0.3, 0.4, 0.3, 0.4, 0.3, 0.4, 0.3, 0.6]}
    RH: {contact_at_start: true, durations: [0.55, 0.3, 0.4, 0.3, 0.4, 0.3, 0.4, 0.3, 0.25]}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
