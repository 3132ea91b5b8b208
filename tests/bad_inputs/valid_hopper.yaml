# A valid task: the case is in its command line (manifest.tsv).
name: valid_hopper
robot: monoped
duration: 2.4
goal:
  base: {pos: [1.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 4}
