# One golden scenario on one engine: run the program from the source root with
# --report, then compare the report with the committed golden.
# Inputs: PROGRAM, ARGS ("|"-separated), BACKEND, GOLDEN, ACTUAL, COMPARE, SOURCE_DIR.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} --backend ${BACKEND} --report ${ACTUAL}
  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# 0 and 1 are outcomes (the golden records which); anything else is an error.
if(NOT (rc STREQUAL "0" OR rc STREQUAL "1"))
  message(FATAL_ERROR "exit status ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT EXISTS ${GOLDEN})
  message(FATAL_ERROR "no golden report ${GOLDEN}: run tests/golden/regenerate.sh")
endif()
execute_process(COMMAND ${COMPARE} ${GOLDEN} ${ACTUAL} RESULT_VARIABLE rc OUTPUT_VARIABLE diff ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "the report differs from its golden (regenerate on purpose with tests/golden/regenerate.sh):\n${diff}${err}")
endif()
