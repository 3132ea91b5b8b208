# ANYmal walking to x = 2.1 in 2.4 s over TOWR's gap terrain (TOWR's default app task).
# Step timing is optimized: with TOWR's fixed walk timing a swing lasts 0.15 s, so a step
# is at most the box length (0.3 m) plus the body's travel during the swing (0.15 m at the
# task's walking speed of about 1 m/s), less than the 0.5 m gap (docs/status.md).
name: anymal_gap
robot: anymal
terrain: gap
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
