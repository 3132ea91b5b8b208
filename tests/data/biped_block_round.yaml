# The biped onto the 0.5 m block to (1.6, 0.2), timing optimized (tests/bench/tasks/biped_block_a.yaml):
# its stage-2 plan cuts a riser between two clearance samples, so one check round with
# clearance points follows (stage 0, stage 1, stage 2, check round 1; session 21, under
# the Nehalem kernel of the goldens). The e2e test e2e_verbose_stages_check_round uses it.
name: biped_block_round
robot: biped
terrain: block
duration: 2.4
goal:
  base: {pos: [1.6, 0.2, nominal]}
gait: {pattern: walk, steps_per_foot: 5, optimize_timing: true}
