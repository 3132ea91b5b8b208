# The thesis' Table 5.1 task (section 5.5.1): a 20 kg biped crosses a 1 m wide gap, 4.4 s,
# 5 steps per foot, step timing optimized (phases >= 0.1 s). Initialised with the biped's
# run gait (flight phases from the start) rather than the thesis' walk: with the biped's
# +-0.25 m range of motion a 1 m gap needs a flight phase, and from the walk the solver
# finds a crossing on the gap's flanks that it cannot lift clear of the rims (docs/status.md).
name: gap_biped
robot: biped
terrain: {type: gap, start: 1.4, width: 1.0, depth: 1.5}
duration: 4.4
goal:
  base: {pos: [3.7, 0, nominal]}
gait:
  pattern: run
  steps_per_foot: 5
  optimize_timing: true
  phase_duration_bounds: [0.1, 2.0]
