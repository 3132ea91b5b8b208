name: x
robot: monoped
duration: 2.4
gait: {pattern: hop, steps_per_foot: 101}
