name: x
robot: monoped
duration: 2.4
goal: {base: {pos: 5}}
