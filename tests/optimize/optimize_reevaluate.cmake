# The re-evaluation stage: after the search, the best two distinct candidates
# run again on a fresh seed, and the base with them when it is not one of
# them; the best there is the result (best.json names the search evaluation it
# re-ran), and a run cut inside that stage resumes to the same history.
# Inputs: PROGRAM, STUDY, WORK_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/../eval/eval_common.cmake)  # eval_untimed
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${WORK_DIR}/whole --jobs 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE summary ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}:\n${err}")
endif()
file(STRINGS ${WORK_DIR}/whole/history.jsonl lines)
list(LENGTH lines n)
# A header, 2 generations of 5, the best two again, and the base unless it is one of them.
if(NOT n EQUAL 13 AND NOT n EQUAL 14)
  message(FATAL_ERROR "expected 13 or 14 history lines, got ${n}")
endif()
list(SUBLIST lines 11 -1 reevaluations)
set(bases 0)
foreach(line IN LISTS reevaluations)
  if(NOT line MATCHES "\"reevaluates\":[0-9]")
    message(FATAL_ERROR "an evaluation after the search is not a re-evaluation:\n${line}")
  endif()
  if(line MATCHES "\"reevaluates\":0[,}]")
    math(EXPR bases "${bases} + 1")
  endif()
endforeach()
list(GET reevaluations -1 last)
if(NOT bases EQUAL 1 OR (n EQUAL 14 AND NOT last MATCHES "\"reevaluates\":0[,}]"))
  message(FATAL_ERROR "the base is not re-evaluated once (after the best two when it is not one of them)")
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
eval_untimed(${WORK_DIR}/whole/history.jsonl whole)
eval_untimed(${WORK_DIR}/cut/history.jsonl cut)
if(NOT rc EQUAL 0 OR NOT whole STREQUAL cut)
  message(FATAL_ERROR "resuming inside the re-evaluation: exit ${rc}, histories differ\n${err}")
endif()
