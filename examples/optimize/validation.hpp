#pragma once
// Held-out validation: the base files and a candidate's, each run on the
// study's held-out seeds (never searched on), per engine the study's
// statistic with a 95% interval, and whether the candidate is better by a
// margin outside both intervals.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "candidate_runs.hpp"
#include "study.hpp"

namespace soccerbiped::optimize {

struct Estimate {
  double value = 0.0;
  std::optional<double> lower, upper;  ///< 95% interval, when the statistic has one
  int trials = 0;
  double fall_rate = 0.0;
};

/// A 95% interval for the study's statistic: Wilson's for success_rate and
/// fraction_within; the distribution-free interval between order statistics
/// for a median or quantile; none for mean, min, max.
Estimate estimate(const Objective& objective, const std::vector<const eval::TrialRecord*>& records);

struct EngineVerdict {
  Estimate base, candidate;
  bool better = false;  ///< the candidate's interval lies beyond the base's, on the better side
};

/// Writes the trials' records to work_dir/base.jsonl and candidate.jsonl.
std::map<std::string, EngineVerdict> validate(const Study& study, const CandidateFiles& candidate,
                                              const Launcher& launcher, const BackendRegistry& backends,
                                              const std::string& work_dir);

/// A Markdown table of the verdicts.
std::string validation_table(const Study& study, const std::map<std::string, EngineVerdict>& verdicts);

}  // namespace soccerbiped::optimize
