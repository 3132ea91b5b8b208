name: goal_unreachable
robot: anymal
terrain: stairs
duration: 2.4
goal: {base: {pos: [2.4, 0, nominal]}}
