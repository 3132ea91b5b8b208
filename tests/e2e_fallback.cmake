# A problem whose stage 0 from its gait pattern does not converge is planned from
# gait.fallback_pattern (docs/formulation-srbd-phase.md, "Staged solve"): the summary says so,
# the written problem.yaml names the pattern it was planned from, and solving that file
# again gives the same plan byte for byte without the first try, at most SKIPPED iterations
# fewer (stage 0 from the problem's own pattern, given up at its give-up iteration, or earlier
# when it has used its share of the CPU time first; the plan does not depend on which).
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
string(FIND "${message_b}" "fallback" at)
if(NOT at EQUAL -1 OR skipped LESS 1 OR skipped GREATER SKIPPED)
  message(FATAL_ERROR "the re-solve took ${iterations_b} iterations against ${iterations_a} "
                      "(expected 1 to ${SKIPPED} fewer): ${message_b}")
endif()
