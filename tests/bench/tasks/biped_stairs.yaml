# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: biped_stairs
robot: biped
terrain: stairs
duration: 2.4
goal:
  base: {pos: [1.5, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 5, optimize_timing: true}
