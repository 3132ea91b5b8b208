# Biped across TOWR's chimney_lr (alternating left/right walls over a pit) to x = 3.0, with
# the step timing optimized. Stage 0 from the walk does not converge on the smoothed terrain;
# the plan is made from the fallback gait, the biped's hop (gait.fallback_pattern: auto;
# docs/formulation-srbd-phase.md, "Staged solve").
name: biped_chimney_lr
robot: biped
terrain: chimney_lr
duration: 2.4
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
