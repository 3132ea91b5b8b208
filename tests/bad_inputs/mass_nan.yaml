name: r
robot:
  name: r
  mass: .nan
  inertia: [[1.2, 0, 0], [0, 5.5, 0], [0, 0, 6]]
  feet: [{name: F, nominal: [0, 0, -0.58]}]
duration: 2.4
