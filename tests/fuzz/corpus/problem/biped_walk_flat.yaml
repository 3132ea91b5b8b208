# Biped walking 1 m on flat ground (stand, 4 walk cycles, stand).
name: biped_walk_flat
robot: biped
terrain: flat
duration: 2.4
goal:
  base: {pos: [1.0, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4}
