name: x
robot: monoped
goal: {base: {pos: [1, 0, nominal}}
