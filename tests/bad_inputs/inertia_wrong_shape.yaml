name: r
robot:
  name: r
  mass: 20
  inertia: [[1.2, 0], [0, 5.5]]
  feet: [{name: F, nominal: [0, 0, -0.58]}]
duration: 2.4
