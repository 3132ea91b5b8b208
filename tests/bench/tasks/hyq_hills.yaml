# A task beyond the public set (tests/bench/results/2026-12-14-session12.md, -session13.md):
# towr-cli batch tests/bench/tasks/*.yaml -j 2 -o DIR
name: hyq_hills
robot: hyq
terrain: ../../../terrains/hills.yaml
duration: 3.0
goal:
  base: {pos: [2.4, 0.3, nominal]}
gait: {pattern: walk, steps_per_foot: 5, optimize_timing: true}
