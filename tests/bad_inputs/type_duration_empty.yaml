name: x
robot: monoped
duration:
