name: x
robot: monoped
durration: 2.4
