# HyQ pushed sideways and forward while standing: initial CoM velocity (0.4, 0.3) m/s; the
# robot trots to wherever it can stop (goal position free, zero velocity at T).
name: zmp_push_recovery
formulation: zmp_vertex
robot: hyq
terrain: flat
duration: 1.6
initial:
  base: {pos: [0, 0, nominal], lin_vel: [0.4, 0.3, 0]}
goal:
  base: {pos: [0, 0, nominal]}
  free: [x, y, z]
gait: {pattern: trot, steps_per_foot: 2}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}
