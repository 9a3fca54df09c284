#include "validation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "objective.hpp"
#include "text_file.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped_programs/statistics.hpp"

namespace soccerbiped::optimize {
namespace {

// Ranks (0-based) j < k with P(X(j) <= q-quantile <= X(k)) >= 95% for n
// samples, by the normal approximation of the binomial: the classical
// distribution-free interval of a quantile.
std::optional<std::pair<std::size_t, std::size_t>> order_statistic_ranks(std::size_t n, double q) {
  const double sd = std::sqrt(n * q * (1 - q));
  const double j = std::floor(n * q - kZ95 * sd), k = std::ceil(n * q + kZ95 * sd);
  if (j < 1 || k > static_cast<double>(n)) return std::nullopt;  // too few trials for an interval
  return std::make_pair(static_cast<std::size_t>(j) - 1, static_cast<std::size_t>(k) - 1);
}

std::string cell(const Estimate& e) {
  if (e.lower && e.upper) return fmt::format("{:.3g} [{:.3g}, {:.3g}]", e.value, *e.lower, *e.upper);
  return fmt::format("{:.3g}", e.value);
}

// The held-out trials stay beside the verdict, for `soccerbiped-eval merge` and other statistics.
void write_records(const std::vector<eval::TrialRecord>& records, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::string lines;
  for (const eval::TrialRecord& r : records) lines += eval::to_json_line(r) + "\n";
  write_text_file(path, lines, "--candidate");
}

}  // namespace

Estimate estimate(const Objective& o, const std::vector<const eval::TrialRecord*>& records) {
  Estimate e;
  e.value = statistic_of(o, records);
  e.trials = static_cast<int>(records.size());
  for (const eval::TrialRecord* r : records) e.fall_rate += r->fell ? 1.0 / e.trials : 0.0;
  if (o.statistic == Statistic::kSuccessRate || o.statistic == Statistic::kFractionWithin) {
    const ProportionInterval ci = wilson_interval(static_cast<int>(std::lround(e.value * e.trials)), e.trials);
    e.lower = ci.lower;
    e.upper = ci.upper;
  } else if (o.statistic == Statistic::kMedian || o.statistic == Statistic::kQuantile) {
    std::vector<double> values = metric_values(o, records);
    std::sort(values.begin(), values.end());
    if (const auto ranks = order_statistic_ranks(values.size(), o.statistic == Statistic::kMedian ? 0.5 : o.quantile)) {
      e.lower = values[ranks->first];
      e.upper = values[ranks->second];
    }
  }
  return e;
}

std::map<std::string, EngineVerdict> validate(const Study& study, const CandidateFiles& candidate,
                                              const Launcher& launcher, const BackendRegistry& backends,
                                              const std::string& work_dir) {
  const CandidateFiles base{study.walk_text, study.skill_text};
  const std::vector<eval::TrialRecord> base_records =
      run_candidate(study, base, study.held_out_seeds, study.held_out_trials, study.held_out_step, launcher,
                    backends, work_dir + "/base");
  const std::vector<eval::TrialRecord> candidate_records = run_candidate(
      study, candidate, study.held_out_seeds, study.held_out_trials, study.held_out_step, launcher, backends,
      work_dir + "/candidate");
  write_records(base_records, work_dir + "/base.jsonl");
  write_records(candidate_records, work_dir + "/candidate.jsonl");
  std::map<std::string, EngineVerdict> out;
  for (const std::string& engine : study.engines) {
    const auto of = [&](const std::vector<eval::TrialRecord>& all) {
      std::vector<const eval::TrialRecord*> mine;
      for (const eval::TrialRecord& r : all)
        if (r.backend == engine) mine.push_back(&r);
      return mine;
    };
    EngineVerdict v{estimate(study.objective, of(base_records)), estimate(study.objective, of(candidate_records)), false};
    if (v.base.upper && v.candidate.lower)
      v.better = study.objective.maximize ? *v.candidate.lower > *v.base.upper : *v.candidate.upper < *v.base.lower;
    else
      v.better = study.objective.maximize ? v.candidate.value > v.base.value : v.candidate.value < v.base.value;
    out[engine] = v;
  }
  return out;
}

std::string validation_table(const Study& study, const std::map<std::string, EngineVerdict>& verdicts) {
  std::string what = objective_label(study.objective);
  for (std::size_t at = 0; (at = what.find('|', at)) != std::string::npos; at += 2) what.insert(at, "\\");  // a Markdown cell
  std::string md = fmt::format(
      "### {} on held-out seeds\n\n| engine | trials | base: {} [95%] | candidate [95%] | falls base / candidate | "
      "better outside both intervals |\n|---|---|---|---|---|---|\n",
      study.name, what);
  for (const std::string& engine : study.engines) {
    const EngineVerdict& v = verdicts.at(engine);
    md += fmt::format("| {} | {} | {} | {} | {:.0f}% / {:.0f}% | {} |\n", engine, v.base.trials, cell(v.base),
                      cell(v.candidate), 100 * v.base.fall_rate, 100 * v.candidate.fall_rate,
                      !v.better ? "no" : v.base.upper ? "yes" : "better (the statistic has no interval)");
  }
  return md;
}

}  // namespace soccerbiped::optimize
