# An optimisation cut short (its history ends inside an evaluation's line)
# resumes to the history of an uninterrupted run: no finished evaluation is
# lost or run again, and the search (seeded) asks for the same candidates.
# Inputs: PROGRAM, STUDY, WORK_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/../eval/eval_common.cmake)  # eval_untimed
file(REMOVE_RECURSE ${WORK_DIR})
function(optimize out)
  execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${out} --jobs 2 ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "soccerbiped-optimize exited with ${rc}:\n${err}")
  endif()
endfunction()

optimize(${WORK_DIR}/whole)
file(STRINGS ${WORK_DIR}/whole/history.jsonl lines)
list(LENGTH lines n)
if(NOT n EQUAL 16)
  message(FATAL_ERROR "expected a header and 15 evaluations (3 generations of 5), got ${n} lines")
endif()
# The header, 7 evaluations, and half of the 8th.
list(SUBLIST lines 0 8 kept)
list(GET lines 8 cut)
string(SUBSTRING "${cut}" 0 40 cut)
string(REPLACE ";" "\n" kept "${kept}")
file(WRITE ${WORK_DIR}/cut/history.jsonl "${kept}\n${cut}")
optimize(${WORK_DIR}/cut --resume)
eval_untimed(${WORK_DIR}/whole/history.jsonl whole)
eval_untimed(${WORK_DIR}/cut/history.jsonl resumed)
if(NOT whole STREQUAL resumed)
  message(FATAL_ERROR "the resumed history differs from the uninterrupted one")
endif()
# The evaluations kept were not run again: their wall times are the old ones.
file(STRINGS ${WORK_DIR}/cut/history.jsonl resumed_lines)
list(GET lines 7 old)
list(GET resumed_lines 7 new)
if(NOT old STREQUAL new)
  message(FATAL_ERROR "evaluation 6 was run again on resume")
endif()
foreach(f best.json best-skill.json best-walk.json history.svg)
  if(NOT EXISTS ${WORK_DIR}/cut/${f})
    message(FATAL_ERROR "the resumed run wrote no ${f}")
  endif()
endforeach()
# Resuming with another study's history is refused.
file(READ ${STUDY} other)
string(REPLACE "\"trials\": 2," "\"trials\": 3," other "${other}")
file(WRITE ${WORK_DIR}/other.json "${other}")
execute_process(COMMAND ${PROGRAM} run ${WORK_DIR}/other.json --out ${WORK_DIR}/cut --resume
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "a history of another study")
  message(FATAL_ERROR "resume with a bad study: exit ${rc}, ${err}")
endif()
# A finished run resumed with one generation more is extended by it, its
# evaluations kept as they were.
file(READ ${STUDY} longer)
string(REPLACE "\"generations\": 2," "\"generations\": 3," longer "${longer}")
file(WRITE ${WORK_DIR}/longer.json "${longer}")
file(COPY ${WORK_DIR}/whole/history.jsonl DESTINATION ${WORK_DIR}/extended)
execute_process(COMMAND ${PROGRAM} run ${WORK_DIR}/longer.json --out ${WORK_DIR}/extended --resume --jobs 2
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(STRINGS ${WORK_DIR}/extended/history.jsonl extended)
list(LENGTH extended n)
list(SUBLIST extended 1 15 extended_head)
list(SUBLIST lines 1 15 whole_head)
if(NOT rc EQUAL 0 OR NOT n EQUAL 21 OR NOT extended_head STREQUAL whole_head)
  message(FATAL_ERROR "extending by a generation: exit ${rc}, ${n} lines (expected 21), ${err}")
endif()

# `plot` draws a history as the run itself did at its end.
execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${WORK_DIR}/whole --resume RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
execute_process(COMMAND ${PROGRAM} plot ${STUDY} --history ${WORK_DIR}/whole/history.jsonl --svg ${WORK_DIR}/plot.svg
  RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ ${WORK_DIR}/plot.svg plotted)
file(READ ${WORK_DIR}/whole/history.svg written)
if(NOT rc EQUAL 0 OR NOT plotted STREQUAL written OR NOT plotted MATCHES "<circle")
  message(FATAL_ERROR "plot: exit ${rc} ${err}, or its SVG differs from the run's")
endif()
