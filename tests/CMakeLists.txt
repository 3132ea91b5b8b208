find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/*_test.cc goes into one GoogleTest binary (one link on a 2-core machine).
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(unit_tests ${TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE towr_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  TOWR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TOWR_CLI_PATH="$<TARGET_FILE:towr-cli>")
add_dependencies(unit_tests towr-cli)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# End-to-end test e2e_<name>: tests/<script>.cmake runs the CLI on a problem file into
# e2e/<name> of the build tree; further arguments are test properties (e.g. ENVIRONMENT).
function(towr_e2e_script name script problem timeout)
  add_test(NAME e2e_${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DPROBLEM=${problem}
                   -DOUT=${CMAKE_BINARY_DIR}/e2e/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake)
  set_tests_properties(e2e_${name} PROPERTIES TIMEOUT ${timeout} ${ARGN})
endfunction()

# End-to-end: a problem solves (exit 0: converged and the plan passes the independent check),
# then `verify` re-checks the written result.
function(towr_e2e_solve timeout)
  foreach(name ${ARGN})
    towr_e2e_script(${name} e2e_solve ${CMAKE_SOURCE_DIR}/problems/${name}.yaml ${timeout})
  endforeach()
endfunction()

# All public srbd_phase problems (docs/status.md).
set(E2E_PROBLEMS hopper_flat biped_walk_flat hyq_walk_flat hyq_trot_flat anymal_flat anymal_slope
    hopper_chimney biped_chimney_lr anymal_block anymal_gap anymal_stairs gap_biped)
# Height-map terrains (issue 3, terrains/).
list(APPEND E2E_PROBLEMS heightmap_rough heightmap_stones heightmap_ledge heightmap_hills)
towr_e2e_solve(600 ${E2E_PROBLEMS})

# zmp_vertex problems (thesis ch. 4): each solves in seconds and passes the independent check.
towr_e2e_solve(300 zmp_walk_hyq zmp_walk_hyq_4steps zmp_trot_hyq zmp_trot_hyq_4steps
    zmp_pace_hyq zmp_pace_hyq_4steps zmp_bound_hyq zmp_bound_hyq_4steps zmp_biped_walk
    zmp_limp_hyq zmp_walk_trot_transition zmp_push_recovery)
# zmp_footholds (thesis ch. 3): the four tasks of thesis Table 3.1, milliseconds each.
towr_e2e_solve(120 footholds_stance footholds_side footholds_forward footholds_backward)
# The resolved problem.yaml of a zmp_footholds result reproduces it byte for byte.
towr_e2e_script(reproducible_footholds_forward e2e_reproduce
                ${CMAKE_SOURCE_DIR}/problems/footholds_forward.yaml 120)

# `solve -v` names each stage of the staged plan (stage 0, 1, 2) before its iterations
# (the monoped across the chimney: a terrain with edges, so stage 1 is without clearance).
towr_e2e_script(verbose_stages e2e_verbose_stages ${CMAKE_SOURCE_DIR}/problems/hopper_chimney.yaml
                120)

# ANYmal across TOWR's chimney (a 72 degree wall over a pit, friction 0.5) is impossible:
# the solve must end within its time limit, exit 1, converged: false, and say so.
add_test(NAME e2e_impossible_anymal_chimney
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli>
                 -DPROBLEM=${CMAKE_SOURCE_DIR}/problems/anymal_flat.yaml
                 "-DEXTRA=--set;terrain=chimney;--set;goal.base.pos=[3.0,0,nominal];--set;solver.max_cpu_time=10"
                 -DOUT=${CMAKE_BINARY_DIR}/e2e/impossible_anymal_chimney
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_expect_fail.cmake)
set_tests_properties(e2e_impossible_anymal_chimney PROPERTIES TIMEOUT 120)

# Deterministic output, and the resolved problem.yaml reproduces the run.
towr_e2e_script(reproducible_hyq_walk_flat e2e_reproduce
                ${CMAKE_SOURCE_DIR}/problems/hyq_walk_flat.yaml 300)

# ANYmal across a 0.7 m gap (tests/data/anymal_gap_wide.yaml): stage 0 from the walk is
# given up at iteration 150 (half of stage 0's 300), or earlier once it has used two thirds
# of the stage-0 time (session 15; Sandybridge on this machine: 150 iterations in 19 s, so
# on a slower one the time rule may come first); it is planned from the bound
# (gait.fallback_pattern auto). One OpenBLAS kernel pinned, so that the stages that run do
# not depend on the CPU's own kernel choice. Sandybridge (needs AVX, which this CI machine
# has), not the goldens' Nehalem: under Nehalem stage 0 from the walk converges at
# iteration 145 (since session 14's barrier strategy) unless the time rule ends it first,
# which on this machine it does at iteration 103, 20.2 s; on a machine 1.4x faster it
# would not, and stage 1 from that plan runs out of time (docs/status.md).
# (Until session 12 this was biped_chimney_lr, whose walk stage 0 converges since the base
# guess moves with the feet.)
add_test(NAME e2e_reproducible_anymal_gap_wide
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli>
                 -DPROBLEM=${CMAKE_CURRENT_SOURCE_DIR}/data/anymal_gap_wide.yaml -DFALLBACK=bound
                 -DSKIPPED=150 -DOUT=${CMAKE_BINARY_DIR}/e2e/reproducible_anymal_gap_wide
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_fallback.cmake)
set_tests_properties(e2e_reproducible_anymal_gap_wide PROPERTIES TIMEOUT 600
                     ENVIRONMENT OPENBLAS_CORETYPE=Sandybridge)

# `solve -v` on PROBLEM prints the solves STAGES (;-list of label beginnings) in this order,
# and summary.json's `solves` and the report agree with them (e2e_verbose_stages.cmake).
# Nehalem pinned, as for the goldens, so that the stages that run do not depend on the CPU.
function(towr_e2e_stages name problem stages)
  add_test(NAME e2e_${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DPROBLEM=${problem}
                   "-DSTAGES=${stages}" -DOUT=${CMAKE_BINARY_DIR}/e2e/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_verbose_stages.cmake)
  set_tests_properties(e2e_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT OPENBLAS_CORETYPE=Nehalem)
endfunction()

# The biped over the slope's crest to (2.1, -0.2) (tests/data/biped_slope_crest.yaml): the
# slope has no edge, so stage 1 starts with the clearance rows; that solve is still far from
# feasible at iteration 150 (without the give-up it wandered for 1511), is given up, and
# stage 1 without the rows and stage 2 plan it (session 20; this machine's own kernel takes
# the same path as Nehalem).
towr_e2e_stages(edge_free_stage1_given_up ${CMAKE_CURRENT_SOURCE_DIR}/data/biped_slope_crest.yaml
                "stage 0: smoothed terrain;stage 1: real terrain, with swing clearance (no edges);stage 1: real terrain, without swing clearance;stage 2: with swing clearance")

# A plan with a check round (tests/data/biped_block_round.yaml): its label and iterations
# in summary.json's `solves` and the report's `solves:` line as printed by -v.
towr_e2e_stages(verbose_stages_check_round ${CMAKE_CURRENT_SOURCE_DIR}/data/biped_block_round.yaml
                "stage 0: smoothed terrain;stage 1: real terrain, without swing clearance;stage 2: with swing clearance;check round 1: penetration")

# The biped running up the stairs within 300 iterations (tests/data/biped_run_stairs_budget.yaml):
# a check round stalled in Ipopt's monotone barrier mode until session 14 (solver option
# never_monotone_mu). Nehalem pinned, as for the goldens.
towr_e2e_script(biped_run_stairs_budget e2e_solve
                ${CMAKE_CURRENT_SOURCE_DIR}/data/biped_run_stairs_budget.yaml 300
                ENVIRONMENT OPENBLAS_CORETYPE=Nehalem)

# Batch and golden files (docs/batch-and-golden.md). The goldens are made and compared with
# one OpenBLAS kernel pinned, so that they do not depend on the CPU's own kernel choice.
set(GOLDEN_PROBLEMS hopper_flat biped_walk_flat hyq_walk_flat hyq_trot_flat anymal_flat anymal_slope)
add_test(NAME golden_public_set
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DSOURCE=${CMAKE_SOURCE_DIR}
                 "-DNAMES=${GOLDEN_PROBLEMS}" -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden
                 -DOUT=${CMAKE_BINARY_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_golden.cmake)
set_tests_properties(golden_public_set PROPERTIES TIMEOUT 900 ENVIRONMENT OPENBLAS_CORETYPE=Nehalem)

# batch -j 2 gives byte-identical results to the sequential solves of the e2e tests.
foreach(name hopper_flat biped_walk_flat hyq_walk_flat hyq_trot_flat)
  set_tests_properties(e2e_${name} PROPERTIES FIXTURES_SETUP e2e_results)
endforeach()
add_test(NAME batch_deterministic
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DSOURCE=${CMAKE_SOURCE_DIR}
                 "-DNAMES=hopper_flat;biped_walk_flat;hyq_walk_flat;hyq_trot_flat"
                 -DREFERENCE=${CMAKE_BINARY_DIR}/e2e -DOUT=${CMAKE_BINARY_DIR}/batch_deterministic
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_batch_deterministic.cmake)
set_tests_properties(batch_deterministic PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED e2e_results)

# The GNU Parallel and Slurm recipes of docs/batch-and-golden.md, run on this machine.
add_test(NAME batch_fanout_recipes
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DSOURCE=${CMAKE_SOURCE_DIR}
                 "-DNAMES=hopper_flat;hyq_walk_flat" -DOUT=${CMAKE_BINARY_DIR}/fanout_recipes
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_recipes.cmake)
set_tests_properties(batch_fanout_recipes PROPERTIES TIMEOUT 300)

# Rendering after a solve (frames, video, plots) and re-rendering the result (issue 4).
towr_e2e_script(render_hopper_flat e2e_render ${CMAKE_SOURCE_DIR}/problems/hopper_flat.yaml 300)

# The end-to-end solves that .ci/run repeats in the sanitizer build (docs/hardening.md).
set_tests_properties(e2e_hopper_flat e2e_zmp_walk_hyq e2e_footholds_forward PROPERTIES LABELS sanitize)
