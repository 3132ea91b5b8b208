# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: anymal_gap_bound
robot: anymal
terrain: gap
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: bound, steps_per_foot: 4, optimize_timing: true}
