# HyQ trot, 16 steps (8 diagonal pairs), 1 m; Thesis Table 4.1, polynomials 0.05 s.
name: zmp_trot_hyq
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 2.4
goal:
  base: {pos: [1, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.15, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.5]}
    RF: {contact_at_start: true, durations: [0.4, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]}
    LH: {contact_at_start: true, durations: [0.4, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]}
    RH: {contact_at_start: true, durations: [0.15, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.5]}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
