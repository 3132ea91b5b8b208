# ANYmal walking to x = 2.1 in 2.4 s over TOWR's block terrain (TOWR's default app task).
name: anymal_block
robot: anymal
terrain: block
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
