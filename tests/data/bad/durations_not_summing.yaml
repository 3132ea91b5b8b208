robot: biped
duration: 2.0
gait:
  phases:
    L: {contact_at_start: true, durations: [0.5, 0.4, 1.0]}
    R: {contact_at_start: true, durations: [2.0]}
