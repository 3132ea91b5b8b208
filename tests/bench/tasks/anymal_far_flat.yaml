# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: anymal_far_flat
robot: anymal
terrain: flat
duration: 3.0
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: trot, steps_per_foot: 6, optimize_timing: false}
