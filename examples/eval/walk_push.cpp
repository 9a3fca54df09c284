// walk-push: the default walk with one torso push whose force, direction,
// start (hence stride phase) and duration are drawn from the ranges file.
// Success = no fall. The detail table breaks the success rate down by force.

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "families.hpp"
#include "pushed_walk.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report.hpp"
#include "summary.hpp"

namespace soccerbiped::eval {
namespace {

constexpr double kForceBin = 100.0;  // [N], width of the detail table's rows

struct WalkPushRanges {
  double duration = 0.0;
  Range push_start, push_duration, force, direction_deg;
};

TrialResult run_trial(const WalkPushRanges& g, const TrialInput& in) {
  // The draw order is part of the reproducibility contract: never reorder.
  PushedWalk w;
  w.name = "walk-push";
  w.backend = in.backend;
  w.duration = g.duration;
  w.seed = in.seed;
  w.overrides = in.overrides;
  w.force = in.rng->uniform(g.force.lower, g.force.upper);
  const double direction_deg = in.rng->uniform(g.direction_deg.lower, g.direction_deg.upper);
  w.direction = direction_deg * M_PI / 180.0;
  w.push_start = in.rng->uniform(g.push_start.lower, g.push_start.upper);
  w.push_duration = in.rng->uniform(g.push_duration.lower, g.push_duration.upper);

  const PushedWalkRun run = run_pushed_walk(w, *in.backends);
  const ScenarioReport& r = run.report;
  TrialResult out;
  out.params = {{"force", w.force},
                {"direction_deg", direction_deg},
                {"push_start", w.push_start},
                {"push_duration", w.push_duration},
                {"duration", w.duration}};
  out.success = r.success;
  out.fell = r.fell;
  const auto if_survived = [&](double v) {
    return r.fell || r.simulation_error ? std::nullopt : std::optional<double>(v);
  };
  out.metrics["mean_speed"] = if_survived(r.mean_speed);
  out.metrics["lateral_offset"] = if_survived(std::abs(r.biped_end.y() - r.biped_start.y()));
  out.metrics["fall_after_push"] =
      r.fall_time ? std::optional<double>(*r.fall_time - w.push_start) : std::nullopt;
  show_run(run, &out);
  return out;
}

TrialFn configure(const RangesSection& s, const RunSettings& settings) {
  s.allow_only({"duration", "push_start", "push_duration", "force", "direction_deg"});
  WalkPushRanges g;
  g.duration = settings.duration ? *settings.duration : s.positive("duration");
  g.push_start = s.range("push_start", 0.0, 1e6);
  g.push_duration = s.range("push_duration", 1e-3, 10.0);
  g.force = s.range("force", 0.0, 1e5);
  g.direction_deg = s.range("direction_deg", -360.0, 360.0);
  const double latest_end = g.push_start.upper + g.push_duration.upper;
  if (latest_end >= g.duration) {
    const std::string reason = fmt::format("{} s ends before the latest push does ({} s)", g.duration, latest_end);
    if (settings.duration) throw DataError("--duration", "", reason);
    s.fail("duration", reason);
  }
  return [g](const TrialInput& in) { return run_trial(g, in); };
}

// Success by force, in bins of kForceBin, one row per engine and bin.
std::string by_force(const std::vector<const TrialRecord*>& records) {
  std::map<std::pair<std::string, int>, std::pair<int, int>> bins;  // (engine, bin) -> (successes, trials)
  std::vector<std::string> engines;
  for (const TrialRecord* r : records) {
    if (!r->params.contains("force")) continue;
    const int bin = static_cast<int>(std::floor(r->params["force"].get<double>() / kForceBin));
    auto& b = bins[{r->backend, bin}];
    b.first += r->success ? 1 : 0;
    b.second += 1;
    if (std::find(engines.begin(), engines.end(), r->backend) == engines.end()) engines.push_back(r->backend);
  }
  std::string md = "Success by push force:\n\n| engine | force [N] | trials | success | 95% CI |\n|---|---|---|---|---|\n";
  for (const std::string& e : engines)
    for (const auto& [key, b] : bins)
      if (key.first == e)
        md += fmt::format("| {} | {:.0f}–{:.0f} | {} | {} | {} |\n", e, key.second * kForceBin,
                          (key.second + 1) * kForceBin, b.second, success_cell(b.first, b.second),
                          interval_cell(b.first, b.second));
  return md;
}

}  // namespace

FamilyDef walk_push_family() {
  FamilyDef f;
  f.name = "walk-push";
  f.summary =
      "the default walk with one torso push of random force, direction and start (stride phase); success = no fall";
  f.metrics = {{"mean_speed", "mean speed [m/s]", 3},
               {"lateral_offset", "lateral offset [m]", 2},
               {"fall_after_push", "fall after push [s]", 2}};
  f.configure = configure;
  f.detail_tables = by_force;
  return f;
}

}  // namespace soccerbiped::eval
