# Monoped hopping 1 m on flat ground (TOWR's default hop task: stand, 4 hops, stand).
name: hopper_flat
robot: monoped
terrain: flat
duration: 2.4
goal:
  base: {pos: [1.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 4}
