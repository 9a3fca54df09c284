# `soccerbiped-eval run --launcher slurm` against the real scheduler (the
# local cluster the fixture started) gives the records and table of
# `--launcher local`, only the timings aside. Inputs: PROGRAM, WORK_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/../eval/eval_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(args run --family kick --trials 8 --backend all --seed 4)
eval_run(${WORK_DIR}/local ${args} --launcher local --jobs 2)
eval_run(${WORK_DIR}/slurm ${args} --launcher slurm --slurm-dir ${WORK_DIR}/job)
eval_untimed(${WORK_DIR}/local.jsonl local)
eval_untimed(${WORK_DIR}/slurm.jsonl slurm)
file(STRINGS ${WORK_DIR}/slurm.jsonl lines)
list(LENGTH lines n)
if(n LESS 16)  # 8 trials on each of at least ODE and Bullet
  message(FATAL_ERROR "Slurm's run holds ${n} records, expected 8 per engine")
endif()
eval_expect_equal("${local}" "${slurm}" "Slurm's and the local run's records")
foreach(t local slurm)
  file(READ ${WORK_DIR}/${t}.md ${t}_table)
  string(REGEX REPLACE "[0-9.]+× \\|" "× |" ${t}_table "${${t}_table}")
endforeach()
eval_expect_equal("${local_table}" "${slurm_table}" "Slurm's and the local run's tables")
# Each of the 8 array tasks ran its own shard: their parts are in the job directory.
file(GLOB parts ${WORK_DIR}/job/part-*.jsonl)
list(LENGTH parts p)
if(NOT p EQUAL 8)
  message(FATAL_ERROR "expected 8 shards from 8 array tasks, found ${p}")
endif()
# A submission Slurm refuses (no such partition) fails the run (exit 1) with sbatch's reason.
execute_process(COMMAND ${PROGRAM} run --family kick --trials 2 --launcher slurm --slurm-dir ${WORK_DIR}/refused
  --sbatch-arg=--partition=no_such_partition RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "sbatch failed \\(exit 1\\).*partition")
  message(FATAL_ERROR "a refused submission: exit ${rc}, ${err}")
endif()
