# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: anymal_turn_block
robot: anymal
terrain: block
duration: 2.4
goal:
  base: {pos: [1.8, 0.3, nominal], rpy: [0, 0, 0.5]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
