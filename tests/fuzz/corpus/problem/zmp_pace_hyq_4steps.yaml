# HyQ pace, 4 steps, 0.2 m; Thesis Table 4.1 second column.
name: zmp_pace_hyq_4steps
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 0.8
goal:
  base: {pos: [0.2, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.1, 0.25, 0.45]}
    RF: {contact_at_start: true, durations: [0.4, 0.25, 0.15]}
    LH: {contact_at_start: true, durations: [0.1, 0.25, 0.45]}
    RH: {contact_at_start: true, durations: [0.4, 0.25, 0.15]}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
