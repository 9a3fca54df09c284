// footsteps: the walk asked for a run of footsteps whose length and width
// wander from the walk's own step (a bounded random walk per step) or are drawn
// afresh each step, optionally turning by a random angle per step, so the
// landing accuracy of requested footsteps is measured over many plans.
// Success = no fall and every requested step landed within the tolerance.
// The detail table pools the steps: the distribution of the landing miss.
// Six families share this code and differ in their ranges only:
// footsteps (length wanders), footsteps-width (width wanders too),
// footsteps-turn (turning plans), footsteps-fresh (every step drawn afresh),
// footsteps-manoeuvre (walk, stop, turn on the spot, walk again: the steps a
// planner asks to get round a ball), footsteps-manoeuvre-hard (the spot turns
// entered from a short moving step, the walk restarted at a drawn length),
// footsteps-aside (walk, stop, step sideways or backward, walk again: the
// steps that would go round a ball facing the aim).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>


#include "families.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report_json.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped::eval {
namespace {

// The walk's own step at its default speed, where each plan starts [m].
constexpr double kNaturalLength = 0.385;
constexpr double kNaturalWidth = 0.2;
constexpr int kMaxSteps = 200;

enum class Draw { kWander, kFresh, kManoeuvre, kAside };

struct FootstepRanges {
  double duration = 0.0;
  int steps = 0;
  Range length, length_change, width, width_change;
  Draw draw = Draw::kWander;
  std::optional<Range> turn;  // each step's turn [rad], + left; empty: straight plans
  // manoeuvre: walks of walk_steps steps, then a stop, then spot_steps steps
  // on the spot each turning a draw from spot_turn [rad] one way.
  Range walk_steps, spot_steps, spot_turn;
  // The harder manoeuvre: the stop cut short at a step drawn from spot_entry
  // [m], so the spot turn starts from a moving step, and the walk after it
  // restarting at a length drawn from restart [m]. Empty: stop to rest, restart at the rate.
  std::optional<Range> spot_entry, restart;
  // aside: after each stop, either aside_steps steps sideways on the spot
  // (a wide step from aside_width and a narrow one from narrow_width [m] by
  // turns, wide first or second: one way or the other) or back_steps steps
  // of a length from back_length [m] (< 0), drawn even odds.
  Range aside_steps, aside_width, narrow_width, back_steps, back_length;
  double tolerance = 0.0;    // [m]
};

// A manoeuvre plan: walk (the length moving toward a drawn one by at most
// length_change's upper bound a step), stop the same way, turn on the spot,
// and again, until the plan has its steps. Turns while walking from `turn`.
// The harder one (spot_entry, restart) draws more, after the others of its walk.
void draw_manoeuvres(const FootstepRanges& g, TrialRng& rng, Scenario* s) {
  const double rate = g.length_change.upper;
  const double width = std::clamp(kNaturalWidth, g.width.lower, g.width.upper);
  double length = std::clamp(kNaturalLength, g.length.lower, g.length.upper);
  std::optional<double> restart;  // the first step's length after a spot turn
  const auto add = [&](double l, double turn) {
    if (static_cast<int>(s->footstep_plan.size()) >= g.steps) return;
    s->footstep_plan.emplace_back(l, width);
    s->footstep_turns.push_back(turn);
  };
  while (static_cast<int>(s->footstep_plan.size()) < g.steps) {
    const double wanted = rng.uniform(g.length.lower, g.length.upper);
    const int walking = static_cast<int>(std::lround(rng.uniform(g.walk_steps.lower, g.walk_steps.upper)));
    for (int k = 0; k < walking; ++k) {
      length = k == 0 && restart ? *restart : std::clamp(wanted, length - rate, length + rate);
      add(length, g.turn ? rng.uniform(g.turn->lower, g.turn->upper) : 0.0);
    }
    const double entry = g.spot_entry ? rng.uniform(g.spot_entry->lower, g.spot_entry->upper) : 0.0;
    while (length > entry) {
      length = std::max(entry, length - rate);
      add(length, 0.0);
    }
    const double way = rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    const int turning = static_cast<int>(std::lround(rng.uniform(g.spot_steps.lower, g.spot_steps.upper)));
    for (int k = 0; k < turning; ++k) add(0.0, way * rng.uniform(g.spot_turn.lower, g.spot_turn.upper));
    length = 0.0;
    if (g.restart) restart = rng.uniform(g.restart->lower, g.restart->upper);
  }
}

// An aside plan: walk (as a manoeuvre does), stop at the rate, then step
// sideways or backward from standing, and walk again from standing; at the
// end, stop.
void draw_asides(const FootstepRanges& g, TrialRng& rng, Scenario* s) {
  const double rate = g.length_change.upper;
  const double width = std::clamp(kNaturalWidth, g.width.lower, g.width.upper);
  double length = std::clamp(kNaturalLength, g.length.lower, g.length.upper);
  const auto add = [&](double l, double w) {
    if (static_cast<int>(s->footstep_plan.size()) < g.steps) s->footstep_plan.emplace_back(l, w);
  };
  const auto count = [&](const Range& r) { return static_cast<int>(std::lround(rng.uniform(r.lower, r.upper))); };
  while (static_cast<int>(s->footstep_plan.size()) < g.steps) {
    const double wanted = rng.uniform(g.length.lower, g.length.upper);
    const int walking = count(g.walk_steps);
    for (int k = 0; k < walking; ++k) add(length = std::clamp(wanted, length - rate, length + rate), width);
    while (length > 0.0) add(length = std::max(0.0, length - rate), width);
    if (rng.uniform(0.0, 1.0) < 0.5) {
      const bool wide_first = rng.uniform(0.0, 1.0) < 0.5;
      const double wide = rng.uniform(g.aside_width.lower, g.aside_width.upper);
      const double narrow = rng.uniform(g.narrow_width.lower, g.narrow_width.upper);
      const int n = count(g.aside_steps);
      for (int k = 0; k < n; ++k) add(0.0, (k % 2 == 0) == wide_first ? wide : narrow);
    } else {
      const double back = rng.uniform(g.back_length.lower, g.back_length.upper);
      const int n = count(g.back_steps);
      for (int k = 0; k < n; ++k) add(back, width);
    }
    add(0.0, width);  // the feet together again before the walk restarts
  }
  // The plan ends standing, its last steps slowing to a stop at the rate:
  // the free walk after a plan is not what this family measures.
  const int stopping = std::min(g.steps, static_cast<int>(std::ceil(g.length.upper / rate - 1e-9)) + 1);
  s->footstep_plan.resize(static_cast<std::size_t>(g.steps - stopping));
  length = s->footstep_plan.empty() ? kNaturalLength : std::max(0.0, s->footstep_plan.back().x());
  while (static_cast<int>(s->footstep_plan.size()) < g.steps)
    s->footstep_plan.emplace_back(length = std::max(0.0, length - rate), width);
}

// A wandering plan (each step's length and width moved by a draw, held in
// range) or a fresh one (each drawn anew), turning by a draw if `turn` is set.
void draw_steps(const FootstepRanges& g, TrialRng& rng, Scenario* s) {
  double length = std::clamp(kNaturalLength, g.length.lower, g.length.upper);
  double width = std::clamp(kNaturalWidth, g.width.lower, g.width.upper);
  for (int k = 0; k < g.steps; ++k) {
    if (g.draw == Draw::kFresh) {
      length = rng.uniform(g.length.lower, g.length.upper);
      width = rng.uniform(g.width.lower, g.width.upper);
    } else {
      length = std::clamp(length + rng.uniform(g.length_change.lower, g.length_change.upper), g.length.lower,
                          g.length.upper);
      width = std::clamp(width + rng.uniform(g.width_change.lower, g.width_change.upper), g.width.lower, g.width.upper);
    }
    s->footstep_plan.emplace_back(length, width);
    if (g.turn) s->footstep_turns.push_back(rng.uniform(g.turn->lower, g.turn->upper));
  }
}

TrialResult run_trial(const FootstepRanges& g, const TrialInput& in) {
  // The draw order is part of the reproducibility contract: never reorder.
  Scenario s;
  s.name = "footsteps";
  s.backend = in.backend;
  s.duration = g.duration;
  s.seed = in.seed;
  s.blow_up_is_error = false;  // a blown-up trial is recorded as a failure; the batch goes on
  if (g.draw == Draw::kManoeuvre)
    draw_manoeuvres(g, *in.rng, &s);
  else if (g.draw == Draw::kAside)
    draw_asides(g, *in.rng, &s);
  else
    draw_steps(g, *in.rng, &s);
  in.overrides->apply(&s);
  const ScenarioReport r = run_scenario(s, *in.backends);

  std::vector<double> misses;  // [m], in plan order
  for (const Footstep& f : r.footsteps)
    if (f.target_W) misses.push_back((f.p_W - *f.target_W).head<2>().norm());
  const bool all_landed = static_cast<int>(misses.size()) == g.steps;

  TrialResult out;
  nlohmann::json plan = nlohmann::json::array();
  for (std::size_t k = 0; k < s.footstep_plan.size(); ++k) {
    const Eigen::Vector2d& f = s.footstep_plan[k];
    if (!s.footstep_turns.empty())
      plan.push_back({f.x(), f.y(), s.footstep_turns[k]});
    else
      plan.push_back({f.x(), f.y()});
  }
  out.params = {{"duration", g.duration}, {"plan", plan}};
  out.fell = r.fell;
  std::vector<double> sorted = misses;
  std::sort(sorted.begin(), sorted.end());
  const bool counted = all_landed && !r.fell && !r.simulation_error;
  const auto if_counted = [&](double v) { return counted ? std::optional<double>(v) : std::nullopt; };
  out.success = counted && sorted.back() <= g.tolerance;
  if (!sorted.empty()) {
    out.metrics["median_miss_cm"] = if_counted(100.0 * sorted[sorted.size() / 2]);
    out.metrics["largest_miss_cm"] = if_counted(100.0 * sorted.back());
  } else {
    out.metrics["median_miss_cm"] = out.metrics["largest_miss_cm"] = std::nullopt;
  }
  const auto within = std::count_if(misses.begin(), misses.end(), [&](double m) { return m <= g.tolerance; });
  out.metrics["within_tolerance_pct"] =
      if_counted(misses.empty() ? 0.0 : 100.0 * static_cast<double>(within) / static_cast<double>(misses.size()));
  out.details = {{"misses", misses}, {"tolerance", g.tolerance}};
  out.sim_time = r.sim_time;
  out.wall_time = r.wall_time;
  out.report_json = report_to_json(r);
  out.non_finite = non_finite_numbers(r);
  // fmt's "{}" prints the shortest text that reads back as the same double.
  out.replay = fmt::format("soccerbiped-walk --backend {} --duration {} --seed {}", in.backend, g.duration, in.seed);
  out.replay += in.overrides->replay_options(ReplayProgram::kWalk);
  for (std::size_t k = 0; k < s.footstep_plan.size(); ++k) {
    const Eigen::Vector2d& f = s.footstep_plan[k];
    out.replay += !s.footstep_turns.empty() ? fmt::format(" --footstep {},{},{}", f.x(), f.y(), s.footstep_turns[k])
                         : fmt::format(" --footstep {},{}", f.x(), f.y());
  }
  return out;
}

TrialFn configure(const RangesSection& s, const RunSettings& settings) {
  s.allow_only({"duration", "steps", "draw", "length", "length_change", "width", "width_change", "turn", "walk_steps",
                "spot_steps", "spot_turn", "spot_entry", "restart", "aside_steps", "aside_width", "narrow_width",
                "back_steps", "back_length", "tolerance"});
  FootstepRanges g;
  g.duration = settings.duration ? *settings.duration : s.positive("duration");
  const double steps = s.number("steps");
  if (steps != std::floor(steps) || steps < 1 || steps > kMaxSteps)
    s.fail("steps", fmt::format("must be a whole number in [1, {}], got {}", kMaxSteps, steps));
  g.steps = static_cast<int>(steps);
  // The bounds of what soccerbiped-walk --footstep accepts.
  g.length = s.range("length", kMinFootstepLength, kMaxFootstepLength);
  g.width = s.range("width", kMinFootstepWidth, kMaxFootstepWidth);
  const std::string draw = s.has("draw") ? s.text("draw") : "wander";
  if (draw != "wander" && draw != "fresh" && draw != "manoeuvre" && draw != "aside")
    s.fail("draw", fmt::format("must be wander, fresh, manoeuvre or aside, got {}", draw));
  g.draw = draw == "fresh"       ? Draw::kFresh
           : draw == "manoeuvre" ? Draw::kManoeuvre
           : draw == "aside"     ? Draw::kAside
                                 : Draw::kWander;
  if (g.draw != Draw::kFresh) {
    g.length_change = s.range("length_change", -0.5, 0.5);
    g.width_change = s.range("width_change", -0.3, 0.3);
  }
  if (g.draw == Draw::kManoeuvre || g.draw == Draw::kAside) {
    if (!(g.length_change.upper > 0.0)) s.fail("length_change", "a manoeuvre's upper bound (its rate) must be > 0");
    if (!(g.length.lower >= 0.0)) s.fail("length", "a manoeuvre walks forward: the lower bound must be >= 0");
    g.walk_steps = s.range("walk_steps", 1.0, 20.0);
  }
  if (g.draw == Draw::kAside) {
    g.aside_steps = s.range("aside_steps", 1.0, 20.0);
    g.aside_width = s.range("aside_width", kMinFootstepWidth, kMaxFootstepWidth);
    g.narrow_width = s.range("narrow_width", kMinFootstepWidth, kMaxFootstepWidth);
    g.back_steps = s.range("back_steps", 1.0, 20.0);
    g.back_length = s.range("back_length", kMinFootstepLength, 0.0);
  }
  if (g.draw == Draw::kManoeuvre) {
    g.spot_steps = s.range("spot_steps", 1.0, 20.0);
    g.spot_turn = s.range("spot_turn", 0.0, kMaxFootstepTurn);
    // A spot turn is a step of length 0: the step before it may be no longer than the rate.
    if (s.has("spot_entry")) g.spot_entry = s.range("spot_entry", 0.0, g.length_change.upper);
    if (s.has("restart")) g.restart = s.range("restart", 0.0, g.length.upper);
  }
  if (s.has("turn")) g.turn = s.range("turn", -kMaxFootstepTurn, kMaxFootstepTurn);
  g.tolerance = s.positive("tolerance");
  // Steps start after 5 s (Scenario::footstep_plan_start) and take 0.45-0.7 s.
  const double needed = 5.0 + 0.75 * g.steps;
  if (g.duration < needed) {
    const std::string reason = fmt::format("{} s is too short for {} steps (at least {} s)", g.duration, g.steps, needed);
    if (settings.duration) throw DataError("--duration", "", reason);
    s.fail("duration", reason);
  }
  return [g](const TrialInput& in) { return run_trial(g, in); };
}

// The pooled misses per engine: quantiles and the share within fixed bounds.
std::string miss_distribution(const std::vector<const TrialRecord*>& records) {
  std::vector<std::pair<std::string, std::vector<double>>> by_engine;  // in record order
  for (const TrialRecord* r : records) {
    if (!r->details.is_object() || !r->details.contains("misses")) continue;
    auto it = std::find_if(by_engine.begin(), by_engine.end(), [&](const auto& e) { return e.first == r->backend; });
    if (it == by_engine.end()) it = by_engine.insert(by_engine.end(), {r->backend, {}});
    for (const auto& m : r->details["misses"]) it->second.push_back(m.get<double>());
  }
  std::string md =
      "Landing miss over all requested steps:\n\n"
      "| engine | steps | median [cm] | 90% [cm] | largest [cm] | ≤ 1 cm | ≤ 2 cm | ≤ 3 cm | ≤ 5 cm |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (auto& [engine, v] : by_engine) {
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const auto q = [&](double p) { return 100.0 * v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))]; };
    const auto share = [&](double bound) {
      const auto n = std::upper_bound(v.begin(), v.end(), bound) - v.begin();
      return fmt::format("{:.0f}%", 100.0 * static_cast<double>(n) / static_cast<double>(v.size()));
    };
    md += fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.1f} | {} | {} | {} | {} |\n", engine, v.size(), q(0.5), q(0.9),
                      100.0 * v.back(), share(0.01), share(0.02), share(0.03), share(0.05));
  }
  return md;
}

FamilyDef footsteps_family(const std::string& name, const std::string& plans) {
  FamilyDef f;
  f.name = name;
  f.summary = "the walk asked for " + plans + "; success = no fall and every step landed within the tolerance";
  f.metrics = {{"median_miss_cm", "median miss [cm]", 1},
               {"largest_miss_cm", "largest miss [cm]", 1},
               {"within_tolerance_pct", "within tolerance [%]", 0}};
  f.configure = configure;
  f.detail_tables = miss_distribution;
  return f;
}

}  // namespace

FamilyDef footsteps_family() {
  return footsteps_family("footsteps", "a run of footsteps whose length wanders per step");
}
FamilyDef footsteps_width_family() {
  return footsteps_family("footsteps-width", "a run of footsteps whose length and width wander per step");
}
FamilyDef footsteps_turn_family() {
  return footsteps_family("footsteps-turn", "a run of footsteps that turn by a random angle per step");
}
FamilyDef footsteps_fresh_family() {
  return footsteps_family("footsteps-fresh", "a run of footsteps each drawn afresh from a length and width range");
}
FamilyDef footsteps_manoeuvre_family() {
  return footsteps_family("footsteps-manoeuvre",
                          "a run of footsteps that walks, stops, turns on the spot and walks again");
}
FamilyDef footsteps_aside_family() {
  return footsteps_family("footsteps-aside",
                          "a run of footsteps that walks, stops, steps sideways or backward and walks again");
}
FamilyDef footsteps_manoeuvre_hard_family() {
  return footsteps_family("footsteps-manoeuvre-hard",
                          "as footsteps-manoeuvre, turning on the spot straight from a short moving step and "
                          "restarting at a drawn length");
}

}  // namespace soccerbiped::eval
