name: r
robot:
  name: r
  mass: 20
  inertia: [[1.2, 0, 0], [0, 5.5, 0], [0, 0, 6]]
  feet: [{name: L, nominal: [0, 0.1, -0.5]}, {name: L, nominal: [0, -0.1, -0.5]}]
duration: 2.4
