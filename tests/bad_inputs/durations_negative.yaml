name: x
robot: monoped
duration: 2.4
gait:
  phases:
    F: {contact_at_start: true, durations: [1.4, -0.2, 1.2]}
