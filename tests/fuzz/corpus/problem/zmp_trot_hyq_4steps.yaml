# HyQ trot, 4 steps (2 diagonal pairs), 0.2 m; Thesis Table 4.1 second column.
name: zmp_trot_hyq_4steps
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 0.6
goal:
  base: {pos: [0.2, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.1, 0.2, 0.3]}
    RF: {contact_at_start: true, durations: [0.3, 0.2, 0.1]}
    LH: {contact_at_start: true, durations: [0.3, 0.2, 0.1]}
    RH: {contact_at_start: true, durations: [0.1, 0.2, 0.3]}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
