# Monoped across TOWR's chimney (a 72 degree wall over a pit) to x = 3.0: needs wall contacts
# and flight phases. The step timing is optimized. With the hop timing fixed the four hops were
# locally infeasible under the range of motion between the nodes for an early planner
# (docs/formulation-srbd-phase.md); today's staged planner solves that task too (28 iterations,
# session 19, tests/bench/towr_compare.py).
name: hopper_chimney
robot: monoped
terrain: chimney
duration: 2.4
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 4, optimize_timing: true}
