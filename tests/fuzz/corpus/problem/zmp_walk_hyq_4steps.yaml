# HyQ walk, 4 steps, 0.2 m; Thesis Table 4.1 second column.
name: zmp_walk_hyq_4steps
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 1.6
goal:
  base: {pos: [0.2, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.5, 0.25, 0.85]}
    RF: {contact_at_start: true, durations: [1.1, 0.25, 0.25]}
    LH: {contact_at_start: true, durations: [0.2, 0.25, 1.15]}
    RH: {contact_at_start: true, durations: [0.8, 0.25, 0.55]}
zmp_vertex: {poly_duration: 0.1, cop_dt: 0.02}
