# libFuzzer targets (docs/hardening.md); built with -DTOWR_FUZZ=ON and clang.
foreach(target fuzz_problem fuzz_heightmap)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE towr_core)
  target_compile_definitions(${target} PRIVATE TOWR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Short runs in ctest (label "fuzz"): the seed corpus and every regression input first, then
# TOWR_FUZZ_RUNS (default 10000) mutated inputs from a fixed seed. New inputs go to a scratch
# corpus in the build tree; the committed corpus is never written.
set(TOWR_FUZZ_RUNS 10000 CACHE STRING "Executions per fuzz target in the ctest short run")
foreach(target problem heightmap)
  add_test(NAME fuzz_${target}_short
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${target}>
                   -DRUNS=${TOWR_FUZZ_RUNS}
                   -DWORK=${CMAKE_BINARY_DIR}/fuzz/${target}
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(fuzz_${target}_short PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
