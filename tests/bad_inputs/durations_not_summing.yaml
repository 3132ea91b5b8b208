name: x
robot: monoped
duration: 2.4
gait:
  phases:
    F: {contact_at_start: true, durations: [0.5, 0.5, 0.5]}
