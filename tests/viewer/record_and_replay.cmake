# Records a short walk as PNG frames (with a trace), then replays the trace to
# a screenshot. Inputs: VIEW (soccerbiped-view), XVFB_RUN, WORK (a scratch dir).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${XVFB_RUN} -a ${VIEW} --duration 0.5 --record ${WORK}/frames --record-fps 10
    --width 160 --height 120 --trace ${WORK}/walk.csv
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "recording: exit status ${rc}\n${err}")
endif()
file(GLOB frames ${WORK}/frames/frame_*.png)
list(LENGTH frames n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "recording 0.5 s at 10 fps wrote ${n} frames, expected 6 (t = 0, 0.1, ..., 0.5 s)\n${err}")
endif()
execute_process(COMMAND ${XVFB_RUN} -a ${VIEW} --replay ${WORK}/walk.csv --screenshot 0.4 ${WORK}/replay.png
    --width 160 --height 120
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/replay.png)
  message(FATAL_ERROR "replay screenshot: exit status ${rc}\n${err}")
endif()
file(SIZE ${WORK}/replay.png size)
if(size LESS 1000)
  message(FATAL_ERROR "the replay screenshot is only ${size} bytes")
endif()
