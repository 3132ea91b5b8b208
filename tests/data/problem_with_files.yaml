# Robot and terrain given as files relative to this problem file (tests).
robot: tripod_robot.yaml
terrain: block_terrain.yaml
duration: 1.0
gait:
  phases:
    A: {contact_at_start: true, durations: [0.4, 0.2, 0.4]}
    B: {durations: [1.0]}
    C: {contact_at_start: true, durations: [0.2, 0.3, 0.5]}
