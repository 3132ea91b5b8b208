find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/*_test.cc goes into one GoogleTest binary (one link on a 2-core machine).
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(unit_tests ${TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE towr_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  TOWR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TOWR_CLI_PATH="$<TARGET_FILE:towr-cli>")
add_dependencies(unit_tests towr-cli)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# End-to-end: each public problem solves (exit 0: converged and the plan passes the
# independent check), then `verify` re-checks the written result.
# Problems of problems/ that do not converge yet are listed in docs/status.md and are
# not registered here until they do (issue 2 stays open for them).
set(E2E_PROBLEMS hopper_flat biped_walk_flat hyq_walk_flat hyq_trot_flat anymal_flat anymal_slope)
foreach(name ${E2E_PROBLEMS})
  add_test(NAME e2e_${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli>
                   -DPROBLEM=${CMAKE_SOURCE_DIR}/problems/${name}.yaml
                   -DOUT=${CMAKE_BINARY_DIR}/e2e/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_solve.cmake)
  set_tests_properties(e2e_${name} PROPERTIES TIMEOUT 600)
endforeach()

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
add_test(NAME e2e_reproducible_hyq_walk_flat
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli>
                 -DPROBLEM=${CMAKE_SOURCE_DIR}/problems/hyq_walk_flat.yaml
                 -DOUT=${CMAKE_BINARY_DIR}/e2e/reproducible_hyq_walk_flat
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_reproduce.cmake)
set_tests_properties(e2e_reproducible_hyq_walk_flat PROPERTIES TIMEOUT 300)

# Rendering after a solve (frames, video, plots) and re-rendering the result (issue 4).
add_test(NAME e2e_render_hopper_flat
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli>
                 -DPROBLEM=${CMAKE_SOURCE_DIR}/problems/hopper_flat.yaml
                 -DOUT=${CMAKE_BINARY_DIR}/e2e/render_hopper_flat
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_render.cmake)
set_tests_properties(e2e_render_hopper_flat PROPERTIES TIMEOUT 300)
