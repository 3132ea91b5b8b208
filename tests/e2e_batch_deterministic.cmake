# Determinism under batch: `towr-cli batch -j 2` writes the same trajectory.csv and phases.csv,
# byte for byte, as the sequential `towr-cli solve` of the e2e tests (REFERENCE/NAME).
# Also checks the summary table: one row per problem, every one Solve_Succeeded.
# Arguments: CLI, SOURCE, OUT, NAMES (;-list), REFERENCE.
file(REMOVE_RECURSE ${OUT})
set(problems "")
foreach(name ${NAMES})
  list(APPEND problems ${SOURCE}/problems/${name}.yaml)
endforeach()
execute_process(COMMAND ${CLI} batch ${problems} -j 2 -o ${OUT} RESULT_VARIABLE rc
                OUTPUT_VARIABLE table)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch exited ${rc}:\n${table}")
endif()
file(STRINGS ${OUT}/summary.csv rows)
list(LENGTH rows n_rows)
list(LENGTH NAMES n_names)
math(EXPR expected "${n_names} + 1")
if(NOT n_rows EQUAL expected)
  message(FATAL_ERROR "summary.csv has ${n_rows} lines, expected ${expected}")
endif()
foreach(name ${NAMES})
  if(NOT table MATCHES "\\| ${name} \\| srbd_phase \\|[^\n]*\\| Solve_Succeeded \\| yes \\|")
    message(FATAL_ERROR "no converged row for ${name} in the table:\n${table}")
  endif()
  foreach(file trajectory.csv phases.csv)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${name}/${file}
                            ${REFERENCE}/${name}/${file} RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      message(FATAL_ERROR "${name}/${file} from batch -j 2 differs from the sequential solve")
    endif()
  endforeach()
endforeach()
