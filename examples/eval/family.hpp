#pragma once
// A scenario family: how to draw trial i's parameters from its own generator,
// run it, and reduce the run to a success flag and a few metrics. A family is
// one FamilyDef built by one function (walk_push_family(), ...); the batch
// runner, the JSON lines, sharding, merging and the tables are shared.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ranges.hpp"
#include "run_overrides.hpp"
#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "trial_record.hpp"
#include "trial_seed.hpp"

namespace soccerbiped::eval {

/// A per-trial number the tables show as a median over trials.
struct Metric {
  std::string key;     ///< key in TrialResult::metrics and the JSON lines
  std::string label;   ///< column heading with its unit, e.g. "fall time [s]"
  int decimals = 2;
};

/// What a trial gets: everything it may depend on, so it is reproducible.
struct TrialInput {
  std::string backend;
  int index = 0;                 ///< in [0, trials)
  int trials = 0;                ///< trials per engine of the whole run
  std::uint32_t seed = 0;        ///< world seed (drawn first from the trial's generator)
  TrialRng* rng = nullptr;       ///< this trial's own generator, for its parameters
  const BackendRegistry* backends = nullptr;
  /// --balance, --contact, --dt and the walk and skill files of the batch (never null).
  const RunOverrides* overrides = nullptr;
};

struct TrialResult {
  nlohmann::json params = nlohmann::json::object();  ///< what was drawn or chosen
  std::map<std::string, std::optional<double>> metrics;
  bool success = false;
  bool fell = false;
  double sim_time = 0.0;         ///< summed over every run of the trial [s]
  double wall_time = 0.0;        ///< [s]
  std::string report_json;       ///< report_to_json of the run the trial shows
  std::vector<std::string> non_finite;  ///< non_finite_numbers of that run's report
  nlohmann::json details;        ///< family-specific extras, or null
  std::string replay;            ///< a command that repeats that run, or empty
};

/// Runs one trial. Called from several threads at once: it must build its own
/// world and touch no shared mutable state.
using TrialFn = std::function<TrialResult(const TrialInput&)>;

/// Command-line values a family honours on top of its ranges section.
struct RunSettings {
  std::optional<double> duration;  ///< --duration: simulated time of each run [s]
};

struct FamilyDef {
  std::string name;
  std::string summary;             ///< one line: what a trial is, what success means
  std::vector<Metric> metrics;     ///< table columns, in order
  /// The skill its trials run ("kick", "dribble"), or empty for a walk family
  /// (which then takes no --skill).
  std::string skill;
  /// Validates the family's ranges section and the settings (throws DataError
  /// naming the file and JSON path, or the option) and returns the trial function.
  std::function<TrialFn(const RangesSection&, const RunSettings&)> configure;
  /// Extra Markdown for the records of this family (all engines), e.g. a
  /// breakdown per push direction; may be empty.
  std::function<std::string(const std::vector<const TrialRecord*>&)> detail_tables;
};

}  // namespace soccerbiped::eval
