#include "objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>
#include <string>

#include "soccerbiped_programs/statistics.hpp"

namespace soccerbiped::optimize {
namespace {

// The q-quantile by linear interpolation between order statistics.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (at - static_cast<double>(below)) * (v[above] - v[below]);
}

}  // namespace

std::vector<double> metric_values(const Objective& o, const std::vector<const eval::TrialRecord*>& records) {
  const double worst = o.maximize ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  std::vector<double> values;
  for (const eval::TrialRecord* r : records) {
    const auto it = r->metrics.find(o.metric);
    if (it != r->metrics.end() && it->second && std::isfinite(*it->second))
      values.push_back(o.absolute ? std::abs(*it->second) : *it->second);
    else if (o.missing_is_worst)
      values.push_back(worst);
  }
  return values;
}

std::string objective_label(const Objective& o) {
  const std::string m = (o.absolute ? "|" + o.metric + "|" : o.metric) + (o.missing_is_worst ? " (none: worst)" : "");
  switch (o.statistic) {
    case Statistic::kSuccessRate: return "success rate";
    case Statistic::kFractionWithin: return fmt::format("fraction with {} ≤ {}", m, o.bound);
    case Statistic::kMedian: return "median " + m;
    case Statistic::kMean: return "mean " + m;
    case Statistic::kMin: return "smallest " + m;
    case Statistic::kMax: return "largest " + m;
    case Statistic::kQuantile: return fmt::format("{}-quantile of {}", o.quantile, m);
  }
  return m;
}

double statistic_of(const Objective& o, const std::vector<const eval::TrialRecord*>& records) {
  const double n = static_cast<double>(records.size());
  if (o.statistic == Statistic::kSuccessRate)
    return std::count_if(records.begin(), records.end(), [](const auto* r) { return r->success; }) / n;
  const std::vector<double> values = metric_values(o, records);
  if (o.statistic == Statistic::kFractionWithin)
    return std::count_if(values.begin(), values.end(), [&](double v) { return std::abs(v) <= o.bound; }) / n;
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  switch (o.statistic) {
    case Statistic::kMedian: return median(values);
    case Statistic::kMean: return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    case Statistic::kMin: return *std::min_element(values.begin(), values.end());
    case Statistic::kMax: return *std::max_element(values.begin(), values.end());
    case Statistic::kQuantile: return quantile(values, o.quantile);
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

Score score_records(const Objective& o, const std::vector<std::string>& engines,
                    const std::vector<eval::TrialRecord>& records) {
  Score s;
  std::vector<double> terms;
  for (const std::string& engine : engines) {
    std::vector<const eval::TrialRecord*> mine;
    for (const eval::TrialRecord& r : records)
      if (r.backend == engine) mine.push_back(&r);
    if (mine.empty()) throw std::runtime_error(fmt::format("no trial records of engine {}", engine));
    EngineScore e;
    e.trials = static_cast<int>(mine.size());
    e.statistic = statistic_of(o, mine);
    for (const eval::TrialRecord* r : mine) {
      e.fall_rate += r->fell ? 1.0 / e.trials : 0.0;
      e.success_rate += r->success ? 1.0 / e.trials : 0.0;
    }
    // No record with the metric (every trial fell, say) scores as badly as a statistic can:
    // a large finite number keeps CMA-ES's ranking well defined.
    const double worst = 1e6;
    const double stat = std::isfinite(e.statistic) ? e.statistic : (o.maximize ? -worst : worst);
    terms.push_back((o.maximize ? -stat : stat) + o.fall_penalty * e.fall_rate);
    s.engines[engine] = e;
  }
  s.objective = o.worst_engine ? *std::max_element(terms.begin(), terms.end())
                               : std::accumulate(terms.begin(), terms.end(), 0.0);
  return s;
}

}  // namespace soccerbiped::optimize
