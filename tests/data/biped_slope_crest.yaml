# The biped walking over TOWR's slope to (2.1, -0.2) in 2.4 s, 4 steps per foot (the issue-6
# sweep's task with --robot biped). The slope has no edge, so stage 1 from the stage-0 plan
# starts with the clearance rows; near the crest that solve does not come near feasible and
# is given up at iteration 150, and stage 1 without the rows and stage 2 plan it
# (tests/CMakeLists.txt, e2e_edge_free_stage1_given_up).
name: biped_slope_crest
robot: biped
terrain: slope
duration: 2.4
goal:
  base:
    pos: [2.1, -0.2, nominal]
gait: {pattern: walk, steps_per_foot: 4}
