name: x
robot: monoped
duration: 2.4
solver: {linear_solver: ma27}
