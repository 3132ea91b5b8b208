# HyQ limping (a trot in which RH lands late and lifts early), 0.8 m.
name: zmp_limp_hyq
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 3.6
goal:
  base: {pos: [0.8, 0, nominal]}
gait: {pattern: limp, steps_per_foot: 4}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
