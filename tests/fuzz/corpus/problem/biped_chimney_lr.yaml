# Biped across TOWR's chimney_lr (alternating left/right walls over a pit) to x = 3.0, with
# the step timing optimized.
name: biped_chimney_lr
robot: biped
terrain: chimney_lr
duration: 2.4
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
