name: x
robot: monoped
duration: 2.4
gait:
  phases:
    F: {contact_at_start: true, durations: [1.2, 0, 1.2]}
