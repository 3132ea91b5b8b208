name: x
robot: monoped
duration: 2.4
goal: {base: {pos: [.inf, 0, nominal]}}
