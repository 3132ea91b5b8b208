# One short fuzz run (tests/fuzz/CMakeLists.txt): replays every regression input, then runs
# RUNS executions starting from a copy of the seed corpus. Fails on any crash, leak, sanitizer
# report or uncaught exception.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${CORPUS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
file(GLOB regressions ${REGRESSIONS}/*)
if(regressions)
  execute_process(COMMAND ${FUZZER} -artifact_prefix=${WORK}/artifacts/ ${regressions}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a regression input fails again (exit ${rc})")
  endif()
endif()
execute_process(COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -max_len=8192 -timeout=10 -rss_limit_mb=2048
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzing found a failure (exit ${rc}); the input is in ${WORK}/artifacts")
endif()
