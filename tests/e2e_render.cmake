# Solves a problem with rendering on (small frames to keep it cheap), checks that the frames,
# motion.mp4, motion.gif and the plots exist, then re-renders the result with `render --video`.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} solve ${PROBLEM} -o ${OUT} -q --render
                        --set output.render.fps=10 --set output.render.width=320
                        --set output.render.height=180
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "solve --render ${PROBLEM} exited ${rc}: ${err}")
endif()
if(err MATCHES "warning")
  message(FATAL_ERROR "solve --render warned: ${err}")
endif()
foreach(f frames/000000.png frames/000010.png motion.mp4 motion.gif plots/gait.png plots/base.png
          plots/foot_heights.png plots/forces.png plots/base_acceleration.png)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "solve --render did not write ${OUT}/${f}")
  endif()
endforeach()
file(REMOVE ${OUT}/motion.mp4)
execute_process(COMMAND ${CLI} render ${OUT} --video -q RESULT_VARIABLE rc3 ERROR_VARIABLE err3)
if(NOT rc3 EQUAL 0 OR NOT EXISTS ${OUT}/motion.mp4)
  message(FATAL_ERROR "render --video exited ${rc3} or wrote no motion.mp4: ${err3}")
endif()
