#pragma once
// Runs a batch's trials as a Slurm array job instead of local worker
// processes: task k of n runs `soccerbiped-eval run ... --shard k/n --jobs C`
// into its own JSON-lines file; the submitter waits, then merges the shards
// in output order. The records are those a local run of the same seed gives
// (only their wall times differ): a trial depends on (seed, family, index) alone.

#include <functional>
#include <string>
#include <vector>

#include "trial_record.hpp"

namespace soccerbiped::eval {

struct SlurmLaunch {
  std::string program;                ///< the soccerbiped-eval executable the tasks run
  std::vector<std::string> run_args;  ///< its "run" arguments, without --shard, --out, --jobs
  int tasks = 2;                      ///< array size (tasks beyond the trial count are not submitted)
  int trials = 0;                     ///< trials per engine, to cap the tasks
  int cpus_per_task = 1;              ///< --cpus-per-task, and each task's --jobs
  std::string work_dir;               ///< scripts, shards, logs; on a file system the nodes share
  std::vector<std::string> sbatch_args;  ///< extra sbatch options (partition, time limit, ...)
  double poll_interval = 0.25;        ///< [s] between squeue polls
};

/// Submits, waits, merges. `on_progress(done)` gets the number of records the
/// shards hold so far. Throws DataError when sbatch or squeue is missing or
/// the work directory cannot be made (bad input: exit 2), std::runtime_error
/// when the submission or a task fails (with the task's log).
std::vector<TrialRecord> run_on_slurm(const SlurmLaunch& launch, const std::vector<std::string>& backend_order,
                                      const std::function<void(int)>& on_progress = {});

/// The running program's own executable (for tasks that run it again).
std::string this_executable();

}  // namespace soccerbiped::eval
