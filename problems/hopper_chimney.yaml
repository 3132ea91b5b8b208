# Monoped across TOWR's chimney (a 72 degree wall over a pit) to x = 3.0: needs wall contacts
# and flight phases. The step timing is optimized: with the hop timing fixed the four hops are
# locally infeasible under the range of motion between the nodes (docs/formulation-srbd-phase.md).
name: hopper_chimney
robot: monoped
terrain: chimney
duration: 2.4
goal:
  base: {pos: [3.0, 0, nominal]}
gait: {pattern: hop, steps_per_foot: 4, optimize_timing: true}
