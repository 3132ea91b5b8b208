# tests/bench/tasks/biped_run_stairs.yaml with 300 iterations (test e2e_biped_run_stairs_budget).
# With Ipopt's monotone fall-back of the adaptive barrier strategy (before session 14) the
# first check round stalled at mu = 0.4 for 809 iterations (349 under OpenBLAS' Nehalem
# kernel); this budget ended that round, which was dropped, and the stage-2 plan before it
# failed the check (exit 1). Without the fall-back the task takes 21.
name: biped_run_stairs_budget
robot: biped
terrain: stairs
duration: 2.4
goal:
  base: {pos: [2.0, 0, nominal]}
gait: {pattern: run, steps_per_foot: 4, optimize_timing: true}
solver: {max_iter: 300}
