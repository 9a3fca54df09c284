# Shards merged equal the unsharded run, records and table (the real-time
# factor column aside), on every engine. Inputs: PROGRAM, RANGES, WORK_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/eval_common.cmake)
file(MAKE_DIRECTORY ${WORK_DIR})
set(args run --family walk-push --trials 4 --backend all --seed 9 --ranges ${RANGES})
eval_run(${WORK_DIR}/whole ${args} --jobs 2)
foreach(i 0 1 2)
  eval_run(${WORK_DIR}/shard${i} ${args} --jobs 2 --shard ${i}/3)
endforeach()
# Shards in any order.
execute_process(COMMAND ${PROGRAM} merge ${WORK_DIR}/shard2.jsonl ${WORK_DIR}/shard0.jsonl ${WORK_DIR}/shard1.jsonl
  --out ${WORK_DIR}/merged.jsonl RESULT_VARIABLE rc OUTPUT_VARIABLE merged_table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR err MATCHES "warning")
  message(FATAL_ERROR "merge exited with ${rc}:\n${err}")
endif()
eval_untimed(${WORK_DIR}/whole.jsonl whole)
eval_untimed(${WORK_DIR}/merged.jsonl merged)
eval_expect_equal("${whole}" "${merged}" "merged shard records and the unsharded ones")
file(READ ${WORK_DIR}/whole.md whole_table)
foreach(t whole_table merged_table)
  string(REGEX REPLACE "[0-9.]+× \\|" "× |" ${t} "${${t}}")
endforeach()
eval_expect_equal("${whole_table}" "${merged_table}" "merged and unsharded tables")
# A shard merged twice is refused.
execute_process(COMMAND ${PROGRAM} merge ${WORK_DIR}/shard0.jsonl ${WORK_DIR}/shard0.jsonl
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "is also in")
  message(FATAL_ERROR "merging a shard twice: exit ${rc}, ${err}")
endif()
