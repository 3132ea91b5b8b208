# ANYmal walking to x = 2.1 in 2.4 s over TOWR's block terrain (TOWR's default app task).
# Step timing is optimized: with TOWR's fixed walk timing (4 steps per foot, 0.15 s swings)
# every stance already uses the whole +-0.15 m box on flat ground, and no plan that clears
# the block and passes the check was found (docs/status.md).
name: anymal_block
robot: anymal
terrain: block
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
