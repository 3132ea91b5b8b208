name: x
robot: monoped
duration: 2.4
duration: 3.0
