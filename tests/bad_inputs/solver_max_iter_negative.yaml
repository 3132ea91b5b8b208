name: x
robot: monoped
duration: 2.4
solver: {max_iter: -5}
