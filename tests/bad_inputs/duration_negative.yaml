name: x
robot: monoped
duration: -2.4
