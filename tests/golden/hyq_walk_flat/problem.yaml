# towr-cli problem, fully resolved: every key explicit (docs/yaml-reference.md)
name: hyq_walk_flat
formulation: srbd_phase
robot:
  name: hyq
  mass: 83
  inertia: [[4.26, 0.0063, -0.193], [0.0063, 8.97, -0.0126], [-0.193, -0.0126, 9.88]]
  feet:
    - {name: LF, nominal: [0.31, 0.29, -0.58]}
    - {name: RF, nominal: [0.31, -0.29, -0.58]}
    - {name: LH, nominal: [-0.31, 0.29, -0.58]}
    - {name: RH, nominal: [-0.31, -0.29, -0.58]}
  range_of_motion: [0.25, 0.2, 0.1]
  max_normal_force: 1000
  foot_vertices: [[0, 0]]
  visual: {leg_lengths: [0.35, 0.35], body_size: [0.75, 0.45, 0.15], mesh: builtin:hyq.obj, mesh_scale: 1, mesh_offset: [0, 0, 0]}
terrain:
  type: flat
  height: 0
  friction: 0.5
duration: 2
initial:
  base: {pos: [0, 0, 0.58], rpy: [0, 0, 0], lin_vel: [0, 0, 0], ang_vel: [0, 0, 0]}
  feet:
    LF: [0.31, 0.29, 0]
    RF: [0.31, -0.29, 0]
    LH: [-0.31, 0.29, 0]
    RH: [-0.31, -0.29, 0]
goal:
  base: {pos: [1, 0, 0.58], rpy: [0, 0, 0], lin_vel: [0, 0, 0], ang_vel: [0, 0, 0]}
  free: [z]
gait:
  pattern: walk
  steps_per_foot: 3
  optimize_timing: false
  phase_duration_bounds: [0.1, 2]
  switch_time_window: 0.5
  fallback_pattern: auto
discretization:
  base_poly_duration: 0.025
  dt_dynamics: 0.025
  dt_range_of_motion: 0.05
  polys_per_swing: 2
  polys_per_stance_force: 3
solver:
  max_iter: 3000
  max_cpu_time: 60
  tol: 0.0001
  hessian: limited-memory
  linear_solver: mumps
  print_level: 0
output:
  sample_dt: 0.01
  render: {frames: true, video: true, fps: 30, width: 960, height: 540}
swing_clearance: {enabled: true, height: 0, samples: 5}
verify:
  lin_residual_rms: 2
  ang_residual_rms: 3
  force_violation_rel: 0.001
  penetration: 0.02
  slip: 0.001
  stance_height: 0.02
  goal_tolerance: 0.02
  omega_consistency: 0.01
  acceleration_consistency: 0.05
  range_of_motion: 0.05
