// walk-speed: speed tracking. Trial i walks straight ahead at speeds[i mod n]
// of the ranges file for `duration` seconds; its speed is the COM's mean
// speed along the heading over [window_start, duration], after the walk has
// settled from its start. Success = no fall and a relative error within the
// tolerance. The SIMBICON walk's bar (0.5 / 1.0 / 1.3 m/s within 5%) is
// this family with its built-in ranges.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "families.hpp"
#include "pushed_walk.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped::eval {
namespace {

struct WalkSpeedRanges {
  double duration = 0.0;      ///< [s]
  double window_start = 0.0;  ///< [s], the mean speed is taken from here to the end
  std::vector<double> speeds; ///< commanded [m/s], one per trial, cycled
  double tolerance = 0.0;     ///< largest |relative error| of a successful trial
};

TrialResult run_trial(const WalkSpeedRanges& g, const TrialInput& in) {
  PushedWalk w;  // with no push: the plain walk, replayable with soccerbiped-walk
  w.name = "walk-speed";
  w.backend = in.backend;
  w.duration = g.duration;
  w.seed = in.seed;
  w.overrides = in.overrides;
  w.speed = g.speeds[static_cast<std::size_t>(in.index) % g.speeds.size()];

  const PushedWalkRun run = run_pushed_walk(w, *in.backends);
  const ScenarioReport& r = run.report;
  TrialResult out;
  out.params = {{"speed", *w.speed}, {"window", {g.window_start, g.duration}}, {"duration", g.duration}};
  out.fell = r.fell;
  if (!r.fell && !r.simulation_error) {
    const double speed = r.mean_speed_along(0.0, g.window_start, g.duration);  // the walk heads +x
    const double error = speed / *w.speed - 1.0;
    out.metrics["speed"] = speed;
    out.metrics["speed_error"] = error;
    out.success = std::abs(error) <= g.tolerance;
  } else {
    out.metrics["speed"] = std::nullopt;
    out.metrics["speed_error"] = std::nullopt;
  }
  show_run(run, &out);
  return out;
}

TrialFn configure(const RangesSection& s, const RunSettings& settings) {
  s.allow_only({"duration", "window_start", "speeds", "tolerance"});
  WalkSpeedRanges g;
  g.duration = settings.duration ? *settings.duration : s.positive("duration");
  g.window_start = s.number("window_start");
  g.speeds = s.numbers("speeds", 0.05, kMaxWalkSpeed);
  g.tolerance = s.positive("tolerance");
  if (g.window_start < 0.0) s.fail("window_start", fmt::format("must be >= 0 s, got {}", g.window_start));
  if (!(g.window_start < g.duration)) {
    const std::string reason = fmt::format("{} s ends before the speed window starts ({} s)", g.duration, g.window_start);
    if (settings.duration) throw DataError("--duration", "", reason);
    s.fail("duration", reason);
  }
  return [g](const TrialInput& in) { return run_trial(g, in); };
}

}  // namespace

FamilyDef walk_speed_family() {
  FamilyDef f;
  f.name = "walk-speed";
  f.summary =
      "the walk asked for a speed (trial i: the i-th of the listed speeds), its mean speed once settled; "
      "success = no fall and the speed within the tolerance";
  f.metrics = {{"speed", "mean speed [m/s]", 3}, {"speed_error", "relative error", 3}};
  f.configure = configure;
  return f;
}

}  // namespace soccerbiped::eval
