#pragma once
// A candidate's objective from its trial records: per engine, the study's
// statistic (a success rate, a fraction within a bound, a median, ...) and
// the fall fraction; then the engines combined. Minimised: a maximised
// statistic enters with its sign turned.

#include <map>
#include <string>
#include <vector>

#include "study.hpp"
#include "trial_record.hpp"

namespace soccerbiped::optimize {

struct EngineScore {
  double statistic = 0.0;      ///< the study's statistic over the engine's records
  double fall_rate = 0.0;      ///< fraction of trials that fell
  double success_rate = 0.0;
  int trials = 0;
};

struct Score {
  std::map<std::string, EngineScore> engines;
  double objective = 0.0;      ///< minimised
};

/// The statistic in words: "0.85-quantile of |rest_error|", "success rate", ...
std::string objective_label(const Objective& objective);

/// The objective's metric over records (|metric| when absolute), in record
/// order; a record without it is left out, or enters as the worst value
/// (+inf when minimising, -inf when maximising) when missing_is_worst.
std::vector<double> metric_values(const Objective& objective, const std::vector<const eval::TrialRecord*>& records);

/// The statistic of one set of records (one engine's); NaN when no record has the metric.
double statistic_of(const Objective& objective, const std::vector<const eval::TrialRecord*>& records);

/// Scores records of every engine in `engines`; throws std::runtime_error
/// when an engine has no record.
Score score_records(const Objective& objective, const std::vector<std::string>& engines,
                    const std::vector<eval::TrialRecord>& records);

}  // namespace soccerbiped::optimize
