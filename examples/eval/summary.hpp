#pragma once
// The Markdown tables of an evaluation: per family, one row per engine with
// trials, success rate and its 95% Wilson interval, falls, the medians of the
// family's metrics and the median real-time factor; then the family's own
// detail tables. Built from the records alone, so `merge` prints the same.

#include <string>
#include <vector>

#include "trial_record.hpp"

namespace soccerbiped::eval {

/// Tables for every family in `records` (sorted as sort_records does), in the
/// order families() lists them.
/// Throws DataError for a record of an unknown family.
std::string summary_tables(const std::vector<TrialRecord>& records);

/// Whether a batch's simulations stayed simulations: per family and engine,
/// trials, falls, trials whose physics blew up and trials with a NaN or
/// infinite number in their record (what a soak must show as zero).
struct Soundness {
  int trials = 0, falls = 0, blow_ups = 0, non_finite = 0;
  std::string table;  ///< Markdown, one row per (family, engine) and a total
};
Soundness soundness(const std::vector<TrialRecord>& records);

/// "7/10 (70%)".
std::string success_cell(int successes, int trials);
/// The 95% Wilson interval in percent, "39.7–89.2%".
std::string interval_cell(int successes, int trials);

}  // namespace soccerbiped::eval
