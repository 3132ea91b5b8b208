# A made-up three-footed robot (tests: any number of feet, per-foot range of motion).
mass: 12.5
inertia: [0.3, 0.5, 0.6]          # diagonal form
feet:
  - {name: A, nominal: [0.3, 0.0, -0.5]}
  - {name: B, nominal: [-0.2, 0.25, -0.5], range_of_motion: [0.1, 0.1, 0.05]}
  - {name: C, nominal: [-0.2, -0.25, -0.5]}
range_of_motion: [0.2, 0.15, 0.1]
max_normal_force: 500
foot_vertices: [[0.02, 0.01], [-0.02, 0.01], [-0.02, -0.01], [0.02, -0.01]]
visual: {leg_lengths: [0.3, 0.3], body_size: [0.5, 0.4, 0.1]}
