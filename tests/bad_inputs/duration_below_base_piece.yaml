name: x
robot: monoped
duration: 1.0e-12
