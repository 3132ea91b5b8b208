robot: anymal
discretization:
  base_poly_duration: 0.1
  dt_dynamics: fast
