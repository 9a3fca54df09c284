# ctest driver: install the build tree to a temporary prefix, build the
# out-of-tree consumer against it and run it; then check that asking for a
# component this installation lacks fails at configure time with a clear message.
#
# Inputs: SB_BUILD_DIR, SB_CONSUMER_DIR, SB_WORK_DIR, SB_COMPONENTS (comma-separated).

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()

set(prefix ${SB_WORK_DIR}/prefix)
file(REMOVE_RECURSE ${SB_WORK_DIR})
run(${CMAKE_COMMAND} --install ${SB_BUILD_DIR} --prefix ${prefix})

string(REPLACE "," ";" wanted "${SB_COMPONENTS}")
list(REMOVE_ITEM wanted core)
string(REPLACE ";" "," components "${wanted}")
run(${CMAKE_COMMAND} -S ${SB_CONSUMER_DIR} -B ${SB_WORK_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release "-DSB_COMPONENTS=${components}")
run(${CMAKE_COMMAND} --build ${SB_WORK_DIR}/consumer)
run(${SB_WORK_DIR}/consumer/consumer)

# A component that was not built must fail at configure time, naming it.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SB_CONSUMER_DIR} -B ${SB_WORK_DIR}/missing
    -DCMAKE_PREFIX_PATH=${prefix} "-DSB_COMPONENTS=ode,physx"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "configuring with a missing component succeeded")
endif()
if(NOT err MATCHES "component 'physx' was not built in this installation")
  message(FATAL_ERROR "unclear message for a missing component:\n${err}")
endif()
message("missing component rejected: ok")
