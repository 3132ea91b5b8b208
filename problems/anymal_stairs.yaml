# ANYmal walking to x = 2.1 in 2.4 s over TOWR's stairs terrain (TOWR's default app task).
# Step timing is optimized, as in anymal_block and anymal_gap: with TOWR's fixed walk timing
# (4 steps per foot, 0.15 s swings) each front foot would have to rise 0.2 m onto the next
# step within 0.15 s while its stance already uses the whole +-0.15 m box; no plan that clears
# the risers and passes the check was found with it (docs/status.md). The goal puts the
# nominal front feet at x = 2.44, 4 cm beyond the top step's drop at 2.4.
name: anymal_stairs
robot: anymal
terrain: stairs
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
