# `solve -v` prints a line naming each solve of the staged plan before its first iteration:
# "-- stage 0: ...", "-- stage 1: ...", "-- stage 2: ..." in this order, each followed by
# iteration 0, and the solve exits 0. STAGES (;-list of label beginnings) replaces these three.
if(NOT DEFINED STAGES)
  set(STAGES "stage 0: smoothed terrain" "stage 1: real terrain" "stage 2: with swing clearance")
endif()
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} solve ${PROBLEM} -o ${OUT} -v --no-render
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "solve ${PROBLEM} -v exited ${rc}:\n${err}")
endif()
set(from 0)
foreach(stage ${STAGES})
  string(FIND "${err}" "\n-- ${stage}" at)
  if(at LESS from)
    message(FATAL_ERROR "no line '-- ${stage}' after position ${from} in the verbose output:\n${err}")
  endif()
  string(SUBSTRING "${err}" ${at} -1 rest)
  if(NOT rest MATCHES "^\n-- [^\n]*\n +0 ")
    message(FATAL_ERROR "'-- ${stage}' is not followed by iteration 0:\n${err}")
  endif()
  math(EXPR from "${at} + 1")
endforeach()
