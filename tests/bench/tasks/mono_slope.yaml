# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: mono_slope
robot: monoped
terrain: slope
duration: 3.0
goal:
  base: {pos: [2.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 6, optimize_timing: true}
