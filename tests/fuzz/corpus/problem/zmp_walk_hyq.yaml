# HyQ walk, 16 steps (one foot swinging at a time), 1 m; Thesis Table 4.1, polynomials 0.1 s.
name: zmp_walk_hyq
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 6.4
goal:
  base: {pos: [1, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.575, 0.3, 1.2, 0.3, 1.2, 0.3, 1.2, 0.3, 1.025]}
    RF: {contact_at_start: true, durations: [1.325, 0.3, 1.2, 0.3, 1.2, 0.3, 1.2, 0.3, 0.275]}
    LH: {contact_at_start: true, durations: [0.2, 0.3, 1.2, 0.3, 1.2, 0.3, 1.2, 0.3, 1.4]}
    RH: {contact_at_start: true, durations: [0.95, 0.3, 1.2, 0.3, 1.2, 0.3, 1.2, 0.3, 0.65]}
zmp_vertex: {poly_duration: 0.1, cop_dt: 0.02}
