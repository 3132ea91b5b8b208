name: x
robot: monoped
duration: 2.4
gait: {pattern: trot}
