# ANYmal walking to x = 2.1 in 2.4 s over TOWR's gap terrain (TOWR's default app task).
name: anymal_gap
robot: anymal
terrain: gap
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
