# A problem whose stage 0 from its gait pattern does not converge is planned from
# gait.fallback_pattern (docs/formulation-srbd-phase.md, "Staged solve"): the summary says so,
# the written problem.yaml names the pattern it was planned from, and solving that file
# again gives the same plan byte for byte without the first try, SKIPPED iterations fewer
# (stage 0 from the problem's own pattern, given up at its give-up iteration), or fewer but
# at least 10 s faster (given up earlier, once it had used two thirds of stage 0's time,
# 20 s of the default budget; the plan does not depend on which).
# Arguments: CLI, PROBLEM, OUT, FALLBACK (the pattern expected), SKIPPED.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} solve ${PROBLEM} -o ${OUT}/a -q --no-render RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "solve ${PROBLEM} exited ${rc}")
endif()
file(READ ${OUT}/a/summary.json summary)
string(JSON message GET "${summary}" message)
string(FIND "${message}" "planned from '${FALLBACK}' (gait.fallback_pattern)" at)
if(at EQUAL -1)
  message(FATAL_ERROR "summary message does not name the fallback '${FALLBACK}': ${message}")
endif()
file(READ ${OUT}/a/problem.yaml resolved)
foreach(line "  pattern: ${FALLBACK}\n" "  fallback_pattern: none\n")
  string(FIND "${resolved}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${OUT}/a/problem.yaml lacks '${line}'")
  endif()
endforeach()
execute_process(COMMAND ${CLI} solve ${OUT}/a/problem.yaml -o ${OUT}/b -q --no-render
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "solve of the resolved ${OUT}/a/problem.yaml exited ${rc}")
endif()
foreach(file trajectory.csv phases.csv problem.yaml)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a/${file} ${OUT}/b/${file}
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${file} of the re-solve differs from the first solve")
  endif()
endforeach()
file(READ ${OUT}/b/summary.json summary_b)
string(JSON message_b GET "${summary_b}" message)
string(JSON iterations_a GET "${summary}" iterations)
string(JSON iterations_b GET "${summary_b}" iterations)
math(EXPR skipped "${iterations_a} - ${iterations_b}")
string(JSON time_a GET "${summary}" solve_time_s)
string(JSON time_b GET "${summary_b}" solve_time_s)
string(REGEX REPLACE "\\..*" "" seconds_a "${time_a}")  # whole seconds
string(REGEX REPLACE "\\..*" "" seconds_b "${time_b}")
math(EXPR saved "${seconds_a} - ${seconds_b}")
string(FIND "${message_b}" "fallback" at)
if(NOT at EQUAL -1 OR NOT (skipped EQUAL SKIPPED OR (skipped GREATER 0 AND skipped LESS SKIPPED
                                                     AND saved GREATER_EQUAL 10)))
  message(FATAL_ERROR "the re-solve took ${iterations_b} iterations in ${time_b} s against "
                      "${iterations_a} in ${time_a} s (expected ${SKIPPED} fewer, or fewer "
                      "and at least 10 s less): ${message_b}")
endif()
