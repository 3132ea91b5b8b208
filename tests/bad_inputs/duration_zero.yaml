name: x
robot: monoped
duration: 0
