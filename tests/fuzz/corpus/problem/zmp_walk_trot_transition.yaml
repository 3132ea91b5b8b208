# HyQ: 8 walking steps, then 6 diagonal trot pairs, 1.5 m (gradual transition by the schedule).
name: zmp_walk_trot_transition
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 4.975
goal:
  base: {pos: [1.5, 0, nominal]}
gait:
  phases:
    LF: {contact_at_start: true, durations: [0.575, 0.3, 1.2, 0.3, 0.85, 0.25, 0.25, 0.25, 0.25, 0.25, 0.5]}
    RF: {contact_at_start: true, durations: [1.325, 0.3, 1.2, 0.3, 0.35, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]}
    LH: {contact_at_start: true, durations: [0.2, 0.3, 1.2, 0.3, 1.475, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]}
    RH: {contact_at_start: true, durations: [0.95, 0.3, 1.2, 0.3, 0.475, 0.25, 0.25, 0.25, 0.25, 0.25, 0.5]}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
