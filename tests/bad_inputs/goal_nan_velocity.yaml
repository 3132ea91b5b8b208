name: x
robot: monoped
duration: 2.4
goal: {base: {lin_vel: [0, .NaN, 0]}}
