# ctest driver: install the build tree to a temporary prefix, build the
# out-of-tree consumer against it and run it; then check that asking for a
# component this installation lacks fails at configure time with a clear message.
#
# Then, when the contract kit was built, a user's own backend (tests/package/
# contract_kit) runs the installed kit: it must pass as is and fail with its
# joint torques reversed.
#
# Inputs: SB_BUILD_DIR, SB_CONSUMER_DIR, SB_KIT_DIR, SB_WORK_DIR, SB_COMPONENTS (comma-separated).

cmake_policy(SET CMP0057 NEW)  # if(... IN_LIST ...)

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

if("contract" IN_LIST wanted AND "ode" IN_LIST wanted)
  run(${CMAKE_COMMAND} -S ${SB_KIT_DIR} -B ${SB_WORK_DIR}/kit -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${SB_WORK_DIR}/kit)
  set(kit ${SB_WORK_DIR}/kit/my_backend_contract)
  execute_process(COMMAND ${kit} good RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "All tests passed \\([0-9]+ assertions in ([0-9]+) test cases\\)")
    message(FATAL_ERROR "the contract kit failed on a faithful backend (${rc}):\n${out}\n${err}")
  endif()
  if(CMAKE_MATCH_1 LESS 20)
    message(FATAL_ERROR "the installed kit ran only ${CMAKE_MATCH_1} checks:\n${out}")
  endif()
  message("contract kit on a user backend: ${CMAKE_MATCH_1} checks passed")
  execute_process(COMMAND ${kit} reversed "a positive torque about each documented joint axis turns the child positively"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT out MATCHES "my-ode")
    message(FATAL_ERROR "the contract kit passed a backend that reverses joint torques (${rc}):\n${out}")
  endif()
  message("contract kit on a backend with reversed torques: failed, as it must")

  # The user's own soccerbiped-walk takes the extra backend like a built-in one.
  set(walk ${SB_WORK_DIR}/kit/my_walk)
  execute_process(COMMAND ${walk} --backend my-ode --duration 2 --report -
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\"backend\": *\"my-ode\"")
    message(FATAL_ERROR "a user's walk program on its own backend failed (${rc}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${walk} --backend physx RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "unknown backend \\(built: [a-z, ]*my-ode\\)")
    message(FATAL_ERROR "a user's walk program named no backends on a bad --backend (${rc}):\n${err}")
  endif()
  message("a user's soccerbiped-walk with its own backend: ok")
endif()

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
