// The soccer families: kick (a penalty from a random start), kick-distance
// (an open-field kick of a commanded length), dribble (a ball near the biped,
// a goal 15–25 m beyond it) and moving-ball (a rolling ball to reach and
// dribble in). Each trial is one run of the skill exactly as the kick or
// dribble program runs it, so its replay command repeats it.

#include <cmath>

#include <fmt/format.h>


#include "families.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report_json.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped::eval {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Where the ball starts and how it rolls, and where the goal or target is.
struct SoccerSetup {
  Eigen::Vector2d ball_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_v_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_W = Eigen::Vector2d::Zero();  ///< goal centre, or the open-field target
  double goal_width = 7.32;
  std::optional<double> distance;                    ///< open field: the commanded kick length
};

struct SoccerRanges {
  double duration = 0.0;
  Range ball_distance, ball_bearing_deg, goal_distance, goal_bearing_deg, ball_speed, goal_width, kick_distance;
  bool goal_bearing_from_ball_line = false;  ///< kick: the goal's bearing is about the biped→ball line
};

Eigen::Vector2d polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

TrialResult run_soccer(const std::string& family, ScenarioSkill skill, const SoccerSetup& set, double duration,
                       const TrialInput& in) {
  Scenario s;
  s.name = family;
  s.skill = skill;
  s.backend = in.backend;
  s.duration = duration;
  s.seed = in.seed;
  s.ball = BallRelease{set.ball_W, set.ball_v_W};
  std::string where;
  if (set.distance) {
    s.kick_target_W = set.goal_W;
    s.kick_distance = set.distance;
    where = fmt::format("--target {},{} --distance {}", set.goal_W.x(), set.goal_W.y(), *set.distance);
  } else {
    GoalDef g;
    g.center_W = set.goal_W;
    g.width = set.goal_width;
    s.goal = g;
    where = fmt::format("--goal {},{} --goal-width {}", set.goal_W.x(), set.goal_W.y(), set.goal_width);
  }
  s.blow_up_is_error = false;  // a blown-up trial is recorded as a failure; the batch goes on
  in.overrides->apply(&s);
  const ScenarioReport r = run_scenario(s, *in.backends);
  TrialResult out;
  out.params = {{"ball", {set.ball_W.x(), set.ball_W.y()}},
                {"ball_velocity", {set.ball_v_W.x(), set.ball_v_W.y()}},
                {set.distance ? "target" : "goal", {set.goal_W.x(), set.goal_W.y()}},
                {"duration", duration}};
  if (set.distance) out.params["distance"] = *set.distance;
  if (!set.distance) out.params["goal_width"] = set.goal_width;
  out.success = r.success;
  out.fell = r.fell;
  const auto opt = [](bool have, double v) { return have ? std::optional<double>(v) : std::nullopt; };
  const bool scored = r.goal && r.goal->scored;
  out.metrics["goal_time"] = opt(scored, scored ? *r.goal->time : 0.0);
  out.metrics["lateral_miss"] =
      opt(r.goal && r.goal->lateral_miss.has_value(), r.goal && r.goal->lateral_miss ? std::abs(*r.goal->lateral_miss) : 0.0);
  if (skill == ScenarioSkill::kKick) {
    out.metrics["ball_speed"] = opt(r.kick.has_value(), r.kick ? r.kick->ball_speed : 0.0);
    out.metrics["attempt"] = opt(r.kick.has_value(), r.kick ? r.kick->attempt : 0.0);
    if (set.distance)
      out.metrics["rest_error"] = opt(r.kick && r.kick->rest_distance.has_value(),
                                      r.kick && r.kick->rest_distance ? (*r.kick->rest_distance - *set.distance) / *set.distance : 0.0);
  } else if (r.ball) {
    const bool touched = r.ball->first_touch_time.has_value();
    out.metrics["first_touch"] = opt(touched, touched ? *r.ball->first_touch_time : 0.0);
    out.metrics["max_ball_com"] = opt(scored, r.ball->max_distance_from_com);
    out.metrics["mean_speed"] = opt(scored, r.ball->mean_speed_after_first_touch);
  }
  if (r.simulation_error)
    for (auto& [key, value] : out.metrics) value.reset();  // numbers from a blown-up state mean nothing
  out.sim_time = r.sim_time;
  out.wall_time = r.wall_time;
  out.report_json = report_to_json(r);
  out.non_finite = non_finite_numbers(r);
  out.replay = fmt::format("soccerbiped-{} --backend {} --duration {} --seed {} --ball {},{}{} {}",
                           skill == ScenarioSkill::kKick ? "kick" : "dribble", in.backend, duration, in.seed,
                           set.ball_W.x(), set.ball_W.y(),
                           set.ball_v_W.isZero() ? std::string()
                                                 : fmt::format(",{},{}", set.ball_v_W.x(), set.ball_v_W.y()),
                           where);
  out.replay += in.overrides->replay_options(ReplayProgram::kSoccer);
  return out;
}

// The draw order is part of the reproducibility contract: never reorder.
SoccerSetup draw(const SoccerRanges& g, const TrialInput& in, bool open_field) {
  SoccerSetup set;
  const double ball_bearing = in.rng->uniform(g.ball_bearing_deg.lower, g.ball_bearing_deg.upper) * kDeg;
  set.ball_W = polar(in.rng->uniform(g.ball_distance.lower, g.ball_distance.upper), ball_bearing);
  const double speed = in.rng->uniform(g.ball_speed.lower, g.ball_speed.upper);
  const double roll = in.rng->uniform(-M_PI, M_PI);
  set.ball_v_W = speed > 0.0 ? polar(speed, roll) : Eigen::Vector2d::Zero();
  const double goal_bearing = in.rng->uniform(g.goal_bearing_deg.lower, g.goal_bearing_deg.upper) * kDeg +
                              (g.goal_bearing_from_ball_line ? ball_bearing : 0.0);
  set.goal_W = set.ball_W + polar(in.rng->uniform(g.goal_distance.lower, g.goal_distance.upper), goal_bearing);
  set.goal_width = in.rng->uniform(g.goal_width.lower, g.goal_width.upper);
  if (open_field) set.distance = in.rng->uniform(g.kick_distance.lower, g.kick_distance.upper);
  return set;
}

TrialFn configure_soccer(const std::string& family, ScenarioSkill skill, bool open_field, const RangesSection& s,
                         const RunSettings& settings) {
  s.allow_only({"duration", "ball_distance", "ball_bearing_deg", "ball_speed", "goal_distance", "goal_bearing_deg",
                "goal_bearing_from_ball_line", "goal_width", "kick_distance"});
  SoccerRanges g;
  g.duration = settings.duration ? *settings.duration : s.positive("duration");
  g.ball_distance = s.range("ball_distance", 0.4, 100.0);
  g.ball_bearing_deg = s.range("ball_bearing_deg", -360.0, 360.0);
  g.ball_speed = s.range("ball_speed", 0.0, 20.0);
  g.goal_distance = s.range("goal_distance", 1.0, 200.0);
  g.goal_bearing_deg = s.range("goal_bearing_deg", -360.0, 360.0);
  g.goal_bearing_from_ball_line = s.number("goal_bearing_from_ball_line") != 0.0;
  g.goal_width = s.range("goal_width", 0.1, 100.0);
  if (open_field) g.kick_distance = s.range("kick_distance", 0.5, 60.0);
  return [family, skill, open_field, g](const TrialInput& in) {
    const SoccerSetup set = draw(g, in, open_field);
    return run_soccer(family, skill, set, g.duration, in);
  };
}

FamilyDef soccer_family(const std::string& name, const std::string& summary, ScenarioSkill skill, bool open_field) {
  FamilyDef f;
  f.name = name;
  f.summary = summary;
  f.skill = skill == ScenarioSkill::kKick ? "kick" : "dribble";
  if (skill == ScenarioSkill::kKick && open_field) {
    f.metrics.push_back({"ball_speed", "ball speed [m/s]", 2});
    f.metrics.push_back({"rest_error", "rest distance error [1]", 3});
  } else if (skill == ScenarioSkill::kKick) {
    f.metrics.push_back({"ball_speed", "ball speed [m/s]", 2});
    f.metrics.push_back({"lateral_miss", "miss at the line, absolute [m]", 2});
    f.metrics.push_back({"attempt", "kicks", 1});
    f.metrics.push_back({"goal_time", "goal time [s]", 1});
  } else {
    f.metrics.push_back({"first_touch", "first touch [s]", 1});
    f.metrics.push_back({"goal_time", "goal time [s]", 1});
    f.metrics.push_back({"max_ball_com", "max ball–COM [m]", 2});
    f.metrics.push_back({"mean_speed", "speed after touch [m/s]", 2});
  }
  f.configure = [name, skill, open_field](const RangesSection& s, const RunSettings& settings) {
    return configure_soccer(name, skill, open_field, s, settings);
  };
  return f;
}

}  // namespace

FamilyDef kick_family() {
  return soccer_family("kick",
                       "a penalty kick: ball 2–5 m away within ±60°, goal 11 m beyond it within ±20° of the "
                       "biped→ball line; success = goal, no fall, still walking 3 s after the kick",
                       ScenarioSkill::kKick, false);
}

FamilyDef kick_long_family() {
  return soccer_family("kick-long",
                       "a long kick: as kick, with the goal 20 m beyond the ball; success = goal, no fall, still "
                       "walking 3 s after the kick",
                       ScenarioSkill::kKick, false);
}

FamilyDef kick_aim_family() {
  return soccer_family("kick-aim",
                       "an aimed kick: as kick, into a goal 2 m wide; success = goal, no fall, still walking 3 s "
                       "after the kick",
                       ScenarioSkill::kKick, false);
}

FamilyDef kick_distance_family() {
  return soccer_family("kick-distance",
                       "an open-field kick of a commanded distance; success = the ball stops within ±20% of it, "
                       "no fall, still walking 3 s after",
                       ScenarioSkill::kKick, true);
}

FamilyDef dribble_family() {
  return soccer_family("dribble",
                       "a dribble: ball 1–3 m away within ±90°, goal 15–25 m beyond it within ±30° of the biped's "
                       "facing; success = goal, no fall",
                       ScenarioSkill::kDribble, false);
}

FamilyDef moving_ball_family() {
  return soccer_family("moving-ball",
                       "a ball 3–5 m away rolling at 0.5–2 m/s in a random direction, dribbled into a goal 15–25 m "
                       "beyond; success = goal, no fall",
                       ScenarioSkill::kDribble, false);
}

}  // namespace soccerbiped::eval
