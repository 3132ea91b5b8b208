name: x
robot: monoped
duration: two seconds
