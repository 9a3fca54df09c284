// push-bisect: for trial i of N, the push direction i·360°/N (+ an offset),
// the largest torso push the walk survives, found by bisection on the force.
// A force "survives" when the walk does not fall with the push started at any
// of the listed start times (stride phases). Bisection assumes survival is
// monotone in the force; the probes are kept in the record to check that.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/sim/report_json.hpp"
#include "families.hpp"
#include "pushed_walk.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "summary.hpp"

namespace soccerbiped::eval {
namespace {

struct BisectRanges {
  double duration = 0.0;
  std::vector<double> push_starts;
  double push_duration = 0.2;
  Range force_bracket;
  double tolerance = 10.0;
  double first_direction_deg = 0.0;
};

struct Probe {
  double force = 0.0;
  bool survived = true;
  int runs = 0;
  std::optional<double> failed_push_start;
  PushedWalkRun last;  // the last run of the probe: the falling one, if any
};

class Bisection {
 public:
  Bisection(const BisectRanges& g, const TrialInput& in, double direction) : g_(g), in_(in), direction_(direction) {}

  Probe probe(double force) {
    Probe p;
    p.force = force;
    // A zero push leaves the walk alone: one run stands for every start.
    const std::size_t n = force > 0 ? g_.push_starts.size() : 1;
    for (std::size_t k = 0; k < n; ++k) {
      PushedWalk w;
      w.name = "push-bisect";
      w.backend = in_.backend;
      w.duration = g_.duration;
      w.seed = in_.seed;
      w.overrides = in_.overrides;
      w.push_start = g_.push_starts[k];
      w.push_duration = g_.push_duration;
      w.force = force;
      w.direction = direction_;
      p.last = run_pushed_walk(w, *in_.backends);
      ++p.runs;
      sim_time_ += p.last.report.sim_time;
      wall_time_ += p.last.report.wall_time;
      if (p.last.report.fell || p.last.report.simulation_error) {  // a push that blows the engine up is not survived
        p.survived = false;
        p.failed_push_start = w.push_start;
        break;
      }
    }
    log_.push_back({{"force", force},
                    {"survived", p.survived},
                    {"runs", p.runs},
                    {"failed_push_start", p.failed_push_start ? nlohmann::json(*p.failed_push_start) : nullptr}});
    runs_ += p.runs;
    return p;
  }

  double sim_time() const { return sim_time_; }
  double wall_time() const { return wall_time_; }
  int runs() const { return runs_; }
  const nlohmann::json& log() const { return log_; }

 private:
  const BisectRanges& g_;
  const TrialInput& in_;
  double direction_;
  double sim_time_ = 0.0, wall_time_ = 0.0;
  int runs_ = 0;
  nlohmann::json log_ = nlohmann::json::array();
};

double direction_of_trial(const BisectRanges& g, const TrialInput& in) {
  double deg = g.first_direction_deg + 360.0 * in.index / in.trials;
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0) deg -= 360.0;
  if (deg <= -180.0) deg += 360.0;
  return deg;
}

TrialResult run_trial(const BisectRanges& g, const TrialInput& in) {
  const double direction_deg = direction_of_trial(g, in);
  Bisection b(g, in, direction_deg * M_PI / 180.0);
  TrialResult out;
  out.params = {{"direction_deg", direction_deg},
                {"push_starts", g.push_starts},
                {"push_duration", g.push_duration},
                {"force_bracket", {g.force_bracket.lower, g.force_bracket.upper}},
                {"tolerance", g.tolerance},
                {"duration", g.duration}};
  Probe low = b.probe(g.force_bracket.lower);
  std::optional<double> survived, fell_at;
  const Probe* shown = &low;
  Probe high, best;
  if (!low.survived) {
    out.fell = true;  // the walk falls even with the weakest push (or none)
    fell_at = low.force;
  } else {
    high = b.probe(g.force_bracket.upper);
    if (high.survived) {
      survived = high.force;  // a lower bound: the bracket is too small
      shown = &high;
    } else {
      best = low;
      double lo = low.force, hi = high.force;
      while (hi - lo > g.tolerance) {
        Probe mid = b.probe(0.5 * (lo + hi));
        if (mid.survived) {
          lo = mid.force;
          best = std::move(mid);
        } else {
          hi = mid.force;
        }
      }
      survived = lo;
      fell_at = hi;
      shown = &best;
      out.success = true;
    }
  }
  out.metrics["survived_force"] = survived;
  out.metrics["fall_force"] = fell_at;
  out.metrics["runs"] = b.runs();
  out.sim_time = b.sim_time();
  out.wall_time = b.wall_time();
  out.report_json = report_to_json(shown->last.report);
  out.non_finite = non_finite_numbers(shown->last.report);
  out.replay = shown->last.replay;
  out.details = {{"probes", b.log()}};
  return out;
}

TrialFn configure(const RangesSection& s, const RunSettings& settings) {
  s.allow_only({"duration", "push_starts", "push_duration", "force_bracket", "tolerance", "first_direction_deg"});
  BisectRanges g;
  g.duration = settings.duration ? *settings.duration : s.positive("duration");
  g.push_starts = s.numbers("push_starts", 0.0, 1e6);
  g.push_duration = s.positive("push_duration");
  g.force_bracket = s.range("force_bracket", 0.0, 1e5);
  if (!(g.force_bracket.upper > g.force_bracket.lower))
    s.fail("force_bracket", fmt::format("upper {} must be > lower {}", g.force_bracket.upper, g.force_bracket.lower));
  g.tolerance = s.positive("tolerance");
  g.first_direction_deg = s.number("first_direction_deg");
  const double latest_end = *std::max_element(g.push_starts.begin(), g.push_starts.end()) + g.push_duration;
  if (latest_end >= g.duration) {
    const std::string reason = fmt::format("{} s ends before the latest push does ({} s)", g.duration, latest_end);
    if (settings.duration) throw DataError("--duration", "", reason);
    s.fail("duration", reason);
  }
  return [g](const TrialInput& in) { return run_trial(g, in); };
}

std::string force_cell(const std::optional<double>& v, const char* prefix = "") {
  return v ? fmt::format("{}{:.0f}", prefix, *v) : std::string("–");
}

// One row per engine and direction.
std::string per_direction(const std::vector<const TrialRecord*>& records) {
  std::string md =
      "Largest survived push per direction (0° = forward, 90° = left):\n\n"
      "| engine | direction [deg] | largest survived [N] | smallest fall [N] | runs |\n|---|---|---|---|---|\n";
  for (const TrialRecord* r : records) {
    const auto metric = [&](const char* k) {
      const auto it = r->metrics.find(k);
      return it == r->metrics.end() ? std::nullopt : it->second;
    };
    const bool above_bracket = !r->success && metric("survived_force");
    md += fmt::format("| {} | {:.0f} | {} | {} | {} |\n", r->backend, r->params.value("direction_deg", 0.0),
                      force_cell(metric("survived_force"), above_bracket ? "≥ " : ""),
                      force_cell(metric("fall_force")), force_cell(metric("runs")));
  }
  return md;
}

}  // namespace

FamilyDef push_bisect_family() {
  FamilyDef f;
  f.name = "push-bisect";
  f.summary =
      "per direction (trial i of N: i·360°/N), the largest torso push survived at every listed start, by bisection; "
      "success = the threshold lies inside the force bracket";
  f.metrics = {{"survived_force", "largest survived [N]", 0},
               {"fall_force", "smallest fall [N]", 0},
               {"runs", "runs", 0}};
  f.configure = configure;
  f.detail_tables = per_direction;
  return f;
}

}  // namespace soccerbiped::eval
