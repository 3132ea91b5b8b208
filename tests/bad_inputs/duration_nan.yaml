name: x
robot: monoped
duration: .nan
