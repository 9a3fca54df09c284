# The re-evaluation stage: after the search, the best two distinct candidates
# run again on a fresh seed; the best there is the result (best.json names the
# search evaluation it re-ran), and a run cut inside that stage resumes to the
# same history. Inputs: PROGRAM, STUDY, WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${WORK_DIR}/whole --jobs 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE summary ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}:\n${err}")
endif()
file(STRINGS ${WORK_DIR}/whole/history.jsonl lines)
list(LENGTH lines n)
if(NOT n EQUAL 13)  # header, 2 generations of 5, 2 re-evaluations
  message(FATAL_ERROR "expected 13 history lines, got ${n}")
endif()
list(GET lines 11 first)
list(GET lines 12 second)
if(NOT first MATCHES "\"reevaluates\":[0-9]" OR NOT second MATCHES "\"reevaluates\":[0-9]")
  message(FATAL_ERROR "the last two evaluations are not re-evaluations:\n${first}\n${second}")
endif()
file(READ ${WORK_DIR}/whole/best.json best)
if(NOT best MATCHES "\"reevaluates\": [0-9]" OR NOT summary MATCHES "re-evaluated on fresh seeds")
  message(FATAL_ERROR "the result is not a re-evaluated candidate:\n${best}\n${summary}")
endif()
# Cut after the first re-evaluation; resume.
list(SUBLIST lines 0 12 kept)
string(REPLACE ";" "\n" kept "${kept}")
file(WRITE ${WORK_DIR}/cut/history.jsonl "${kept}\n")
execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${WORK_DIR}/cut --resume --jobs 2 RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
foreach(d whole cut)
  file(READ ${WORK_DIR}/${d}/history.jsonl text)
  string(REGEX REPLACE "\"wall_time\":[-+0-9.eE]+,?" "" ${d} "${text}")
endforeach()
if(NOT rc EQUAL 0 OR NOT whole STREQUAL cut)
  message(FATAL_ERROR "resuming inside the re-evaluation: exit ${rc}, histories differ\n${err}")
endif()
