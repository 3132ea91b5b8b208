# HyQ walking 1 m in 2 s on flat ground.
name: hyq_walk_flat
robot: hyq
terrain: flat
duration: 2.0
goal:
  base: {pos: [1.0, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 3}
