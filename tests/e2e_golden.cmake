# Golden-file regression (docs/batch-and-golden.md): solves the problems NAMES with
# `towr-cli batch -j 2` into OUT, then `towr-cli compare OUT/NAME GOLDEN/NAME` for each.
# Run with OPENBLAS_CORETYPE pinned (the ctest sets it), the same kernel the goldens were made
# with. Arguments: CLI, SOURCE (repository root), OUT, NAMES (;-list), GOLDEN.
file(REMOVE_RECURSE ${OUT})
set(problems "")
foreach(name ${NAMES})
  list(APPEND problems ${SOURCE}/problems/${name}.yaml)
endforeach()
# The batch exit code is not the verdict: a golden may record a converged plan that fails
# verify; compare checks that the verdict did not change.
execute_process(COMMAND ${CLI} batch ${problems} -j 2 -o ${OUT} -q RESULT_VARIABLE rc)
if(NOT EXISTS ${OUT}/summary.csv)
  message(FATAL_ERROR "batch exited ${rc} without ${OUT}/summary.csv")
endif()
set(failed "")
foreach(name ${NAMES})
  execute_process(COMMAND ${CLI} compare ${OUT}/${name} ${GOLDEN}/${name} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(APPEND failed "${name} (compare exited ${rc})")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "golden mismatch: ${failed}\nIf the change is intended, refresh with "
                      "tests/golden/refresh.sh and explain why in the commit message.")
endif()
