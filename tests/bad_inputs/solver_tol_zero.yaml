name: x
robot: monoped
duration: 2.4
solver: {tol: 0}
