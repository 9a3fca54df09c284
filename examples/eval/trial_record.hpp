#pragma once
// One trial's line in the JSON-lines output (schema "soccerbiped.eval-trial/1"):
// who ran it (family, backend, trial index, seeds), what was randomised, the
// family's metrics, and the full scenario report of DESIGN.md.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace soccerbiped::eval {

struct TrialRecord {
  std::string family;
  std::string backend;
  int trial = 0;                 ///< index in [0, trials)
  int trials = 0;                ///< trials per engine of the whole (unsharded) run
  std::uint64_t base_seed = 0;   ///< --seed of the run
  std::uint32_t seed = 0;        ///< the world seed of this trial
  nlohmann::json params = nlohmann::json::object();  ///< the randomised parameters, SI units
  std::map<std::string, std::optional<double>> metrics;  ///< empty optional: not applicable
  bool success = false;
  bool fell = false;
  double sim_time = 0.0;         ///< simulated time of every run of the trial [s]
  double wall_time = 0.0;        ///< and the wall-clock time it took [s]
  nlohmann::json report;         ///< report_to_json of the run the trial shows
  nlohmann::json details;        ///< family-specific extras, or null
  std::string replay;            ///< a command that repeats `report`'s run, or empty
  /// JSON pointers of the numbers (in the report, or "/metrics/<key>") that
  /// were NaN or infinite; a sound trial has none.
  std::vector<std::string> non_finite;

  double real_time_factor() const { return wall_time > 0 ? sim_time / wall_time : 0.0; }
};

/// One compact JSON line (no newline); keys in a fixed order.
std::string to_json_line(const TrialRecord& record);
/// Parses a line written by to_json_line; throws DataError naming `where`
/// (e.g. "a.jsonl:3") when it is not a trial record.
TrialRecord record_from_json_line(const std::string& line, const std::string& where);
/// Every record of a JSON-lines file (blank lines skipped); throws DataError.
std::vector<TrialRecord> read_records(const std::string& path);

/// The output order: backend (as the registry lists them, unknown names after,
/// alphabetically), then family, then trial index.
void sort_records(std::vector<TrialRecord>* records, const std::vector<std::string>& backend_order);

}  // namespace soccerbiped::eval
