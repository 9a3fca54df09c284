# A 2-generation optimisation whose evaluations run as Slurm array jobs has
# the history of the same study run locally, only the wall times aside.
# Inputs: PROGRAM, STUDY, WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
foreach(launcher local slurm)
  execute_process(COMMAND ${PROGRAM} run ${STUDY} --out ${WORK_DIR}/${launcher} --launcher ${launcher} --jobs 2
    RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "soccerbiped-optimize --launcher ${launcher} exited with ${rc}:\n${err}")
  endif()
  file(READ ${WORK_DIR}/${launcher}/history.jsonl text)
  string(REGEX REPLACE "\"wall_time\":[-+0-9.eE]+,?" "" ${launcher} "${text}")
  file(READ ${WORK_DIR}/${launcher}/best-skill.json best_${launcher})
endforeach()
if(NOT local STREQUAL slurm)
  message(FATAL_ERROR "the Slurm history differs from the local one")
endif()
if(NOT best_local STREQUAL best_slurm)
  message(FATAL_ERROR "the best skill files differ")
endif()
