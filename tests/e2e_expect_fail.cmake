# A physically impossible task must end with exit 1 and converged: false (never a plan that
# claims success). Arguments: CLI, PROBLEM, OUT, EXTRA (a ;-list of extra CLI arguments).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} solve ${PROBLEM} -o ${OUT} -q --no-render ${EXTRA}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit 1 for an impossible task, got ${rc}: ${err}")
endif()
file(READ ${OUT}/summary.json summary)
string(FIND "${summary}" "\"converged\": false" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "summary.json does not say converged: false")
endif()
string(FIND "${err}" "did not converge" pos2)
if(pos2 EQUAL -1)
  message(FATAL_ERROR "the message does not say that the solve did not converge: ${err}")
endif()
