name: broken
mass: -3
inertia: [1, 1, 1]
feet:
  - {name: F, nominal: [0, 0, -0.5]}
