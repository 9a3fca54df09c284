#pragma once
// Runs a family's trials on several engines in parallel: workers take the
// next (engine, trial) job as soon as they are free, each trial builds its own
// world from its own seeded generator, and results come back in trial order
// whatever order they finish in.
//
// The workers are processes (fork), not threads: ODE 0.16 steps every world
// that has no threading implementation of its own through one process-wide
// default whose fake synchronisation aborts ("WaitWakeup") when two threads
// step worlds at once. Processes also keep a crashing trial from taking the
// batch down with it. With one job everything runs in this process.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "family.hpp"
#include "run_overrides.hpp"
#include "soccerbiped/world/backend_registry.hpp"
#include "trial_record.hpp"

namespace soccerbiped::eval {

/// The deterministic slice `index` of `count`: trials with trial % count == index.
struct Shard {
  int index = 0;
  int count = 1;
};

/// Parses "i/n" with 0 <= i < n; throws DataError naming --shard.
Shard parse_shard(const std::string& text);

struct BatchPlan {
  const FamilyDef* family = nullptr;
  TrialFn trial;                      ///< from family->configure
  std::vector<std::string> backends;  ///< engines, in output order
  int trials = 0;                     ///< per engine, of the whole run
  std::uint64_t base_seed = 0;
  Shard shard;
  int jobs = 1;                       ///< worker processes (1: run in this process)
  RunOverrides overrides;             ///< --balance, --contact, --dt, files: handed to every trial
};

/// The (backend, trial) pairs of the shard, in output order.
std::vector<std::pair<std::string, int>> batch_jobs(const BatchPlan& plan);

/// Runs one trial in this process.
TrialRecord run_trial(const BatchPlan& plan, const BackendRegistry& backends, const std::string& backend, int trial);

/// Runs the plan. `on_record` receives the records in output order, each as
/// soon as it and every earlier one are done (so output can be streamed);
/// `on_progress(done, total)` is called after each trial. The first trial
/// that throws (or whose worker dies) stops the batch: a DataError is
/// rethrown as it was, anything else as std::runtime_error naming the trial.
/// Must be called while this process runs no other threads (it forks).
std::vector<TrialRecord> run_batch(const BatchPlan& plan, const BackendRegistry& backends,
                                   const std::function<void(const TrialRecord&)>& on_record = {},
                                   const std::function<void(int, int)>& on_progress = {});

}  // namespace soccerbiped::eval
