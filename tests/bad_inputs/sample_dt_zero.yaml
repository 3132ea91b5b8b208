name: x
robot: monoped
duration: 2.4
output: {sample_dt: 0}
