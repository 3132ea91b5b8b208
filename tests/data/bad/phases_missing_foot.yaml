robot: biped
duration: 2.0
gait:
  optimize_timing: true
  phases:
    L: {contact_at_start: true, durations: [2.0]}
