# ANYmal across a 0.7 m gap (problems/anymal_gap.yaml has 0.5 m), to x = 2.2 in 2.8 s: stage 0
# from the walk does not converge (given up at iteration 150), stage 0 from the fallback bound
# does, and the plan made from it passes the check. The e2e test of gait.fallback_pattern
# (tests/CMakeLists.txt) solves it.
name: anymal_gap_wide
robot: anymal
terrain: {type: gap, width: 0.7}
duration: 2.8
goal:
  base: {pos: [2.2, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4, optimize_timing: true}
