name: x
robot: monoped
duration: 2.4
gait:
  phases:
    G: {contact_at_start: true, durations: [2.4]}
