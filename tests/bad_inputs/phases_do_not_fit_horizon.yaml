name: x
robot: anymal
terrain: block
duration: 0.3
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
