# The fan-out recipes of docs/batch-and-golden.md, run locally:
#  - docs/recipes/parallel_ssh.sh with HOSTS=":" (GNU Parallel on this machine; the same
#    command as over ssh, minus the hosts),
#  - docs/recipes/slurm_array.sbatch executed once per array index with SLURM_ARRAY_TASK_ID set
#    (what Slurm does; the scheduler itself is not tested),
# each followed by `batch --merge`. Arguments: CLI, SOURCE, OUT, NAMES (;-list).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(problems "")
foreach(name ${NAMES})
  list(APPEND problems problems/${name}.yaml)
endforeach()
list(LENGTH NAMES n)

function(check_summary dir)
  file(READ ${dir}/summary.csv text)
  string(REGEX MATCHALL "\n" newlines "${text}")
  list(LENGTH newlines n_lines)
  math(EXPR expected "${n} + 1")
  if(NOT n_lines EQUAL expected)
    message(FATAL_ERROR "${dir}/summary.csv has ${n_lines} lines, expected ${expected}:\n${text}")
  endif()
  foreach(name ${NAMES})
    if(NOT EXISTS ${dir}/${name}/trajectory.csv)
      message(FATAL_ERROR "${dir}/${name}/trajectory.csv missing")
    endif()
    if(NOT text MATCHES "\n${name},srbd_phase,[^,]*,[^,]*,Solve_Succeeded,true,")
      message(FATAL_ERROR "${dir}/summary.csv: no converged row for ${name}:\n${text}")
    endif()
  endforeach()
endfunction()

execute_process(COMMAND ${CMAKE_COMMAND} -E env HOSTS=: JOBS=2 TOWR_CLI=${CLI}
                        ${SOURCE}/docs/recipes/parallel_ssh.sh ${OUT}/parallel ${problems}
                WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "parallel recipe exited ${rc}:\n${out}\n${err}")
endif()
check_summary(${OUT}/parallel)

string(REPLACE ";" "\n" lines "${problems}")
file(WRITE ${OUT}/problems.txt "${lines}\n")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=${i} TOWR_CLI=${CLI}
                          ${SOURCE}/docs/recipes/slurm_array.sbatch ${OUT}/problems.txt ${OUT}/slurm
                  WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "slurm array task ${i} exited ${rc}")
  endif()
endforeach()
execute_process(COMMAND ${CLI} batch --merge ${OUT}/slurm -o ${OUT}/slurm -q RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch --merge of the slurm results exited ${rc}")
endif()
check_summary(${OUT}/slurm)
