robot: anymal
goal:
  base: {pos: [1, 0, nominal}
duration: 2
