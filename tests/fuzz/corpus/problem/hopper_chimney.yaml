# Monoped across TOWR's chimney (a 72 degree wall over a pit) to x = 3.0: needs wall contacts
# and flight phases.
name: hopper_chimney
robot: monoped
terrain: chimney
duration: 2.4
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 4}
