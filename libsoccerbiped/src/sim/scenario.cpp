#include "soccerbiped/sim/scenario.hpp"

#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {
namespace {

constexpr double kMaxFieldRadius = 1000.0;  // [m]

// A footstep out of a leg's reach is refused here: the walk would only clamp
// it (CapturePointBalance) or miss it, and the caller should know.
void validate_footstep_plan(const Scenario& s) {
  for (std::size_t i = 0; i < s.footstep_plan.size(); ++i) {
    const Eigen::Vector2d& f = s.footstep_plan[i];
    if (!(f.x() >= kMinFootstepLength && f.x() <= kMaxFootstepLength && f.y() >= kMinFootstepWidth &&
          f.y() <= kMaxFootstepWidth))
      throw DataError("scenario", fmt::format("footstep_plan/{}", i),
                      fmt::format("({}, {}) m is unreachable: length must be in [{}, {}] and width in [{}, {}] m "
                                  "(narrower would cross the stance foot)",
                                  f.x(), f.y(), kMinFootstepLength, kMaxFootstepLength, kMinFootstepWidth,
                                  kMaxFootstepWidth));
  }
  if (!s.footstep_turns.empty() && s.footstep_turns.size() != s.footstep_plan.size())
    throw DataError("scenario", "footstep_turns",
                    fmt::format("has {} turns for {} footsteps (one per step, or none)", s.footstep_turns.size(),
                                s.footstep_plan.size()));
  for (std::size_t i = 0; i < s.footstep_turns.size(); ++i)
    if (!(std::abs(s.footstep_turns[i]) <= kMaxFootstepTurn))
      throw DataError("scenario", fmt::format("footstep_turns/{}", i),
                      fmt::format("must be within ±{} rad per step, got {}", kMaxFootstepTurn, s.footstep_turns[i]));
}

// The footstep dribble and the kick on placed feet plan footsteps and swing
// touches only the footstep walk follows.
void validate_footstep_skills(const Scenario& s) {
  const bool footstep_walk = s.controller && s.controller->balance == BalanceStrategyKind::kCapturePoint;
  if (s.skill == ScenarioSkill::kDribble && s.soccer && s.soccer->footstep_dribble.enabled && !footstep_walk)
    throw DataError(s.soccer->source, "/footstep_dribble/enabled",
                    "the footstep dribble needs the footstep walk (--balance capture-point)");
  if (s.skill == ScenarioSkill::kKick && s.soccer && s.soccer->footstep_kick.enabled) {
    if (!footstep_walk)
      throw DataError(s.soccer->source, "/footstep_kick/enabled",
                      "the kick on placed feet needs the footstep walk (--balance capture-point)");
    if (!s.soccer->footstep_dribble.enabled)
      throw DataError(s.soccer->source, "/footstep_kick/enabled",
                      "the kick on placed feet is planned by the footstep dribble: enable /footstep_dribble too");
  }
}

}  // namespace

void validate_scenario(const Scenario& s) {
  if (!(s.dt > 0) || !std::isfinite(s.dt)) throw DataError("scenario", "dt", fmt::format("must be > 0, got {}", s.dt));
  if (s.dt < kMinScenarioDt)
    throw DataError("scenario", "dt", fmt::format("must be >= {} s, got {}", kMinScenarioDt, s.dt));
  if (!(s.duration > 0) || !std::isfinite(s.duration))
    throw DataError("scenario", "duration", fmt::format("must be > 0, got {}", s.duration));
  if (s.duration > kMaxScenarioDuration)
    throw DataError("scenario", "duration", fmt::format("must be <= {} s, got {}", kMaxScenarioDuration, s.duration));
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const Push& p = s.pushes[i];
    if (!std::isfinite(p.start) || p.start < 0 || !(p.duration > 0) || !std::isfinite(p.duration) ||
        !p.force_W.allFinite())
      throw DataError("scenario", fmt::format("pushes/{}", i),
                      "start must be >= 0, duration > 0 and the force finite");
  }
  if (s.speed && (!std::isfinite(*s.speed) || *s.speed < 0 || *s.speed > kMaxWalkSpeed))
    throw DataError("scenario", "speed", fmt::format("must be in [0, {}] m/s, got {}", kMaxWalkSpeed, *s.speed));
  const auto event_time = [](double time, const std::string& path) {
    if (!std::isfinite(time) || time < 0) throw DataError("scenario", path, fmt::format("time must be >= 0, got {}", time));
  };
  for (std::size_t i = 0; i < s.headings.size(); ++i) {
    event_time(s.headings[i].time, fmt::format("headings/{}", i));
    const double h = s.headings[i].heading;
    if (!(std::abs(h) <= kMaxHeading))
      throw DataError("scenario", fmt::format("headings/{}", i),
                      fmt::format("heading must be within ±{:.4g} rad (radians, not degrees), got {}", kMaxHeading, h));
  }
  for (std::size_t i = 0; i < s.speeds.size(); ++i) {
    event_time(s.speeds[i].time, fmt::format("speeds/{}", i));
    const double v = s.speeds[i].speed;
    if (!(v >= 0 && v <= kMaxWalkSpeed))
      throw DataError("scenario", fmt::format("speeds/{}", i), fmt::format("must be in [0, {}] m/s, got {}", kMaxWalkSpeed, v));
  }
  for (std::size_t i = 0; i < s.lateral_speeds.size(); ++i) {
    event_time(s.lateral_speeds[i].time, fmt::format("lateral_speeds/{}", i));
    const double v = s.lateral_speeds[i].lateral_speed;
    if (!(std::abs(v) <= kMaxLateralSpeed))
      throw DataError("scenario", fmt::format("lateral_speeds/{}", i),
                      fmt::format("must be in [-{0}, {0}] m/s, got {1}", kMaxLateralSpeed, v));
  }
  if (!(std::abs(s.command.heading) <= kMaxHeading))
    throw DataError("scenario", "heading",
                    fmt::format("must be within ±{:.4g} rad (radians, not degrees), got {}", kMaxHeading, s.command.heading));
  validate_footstep_plan(s);
  if (!(s.gain_scale > 0 && s.gain_scale <= kMaxGainScale))
    throw DataError("scenario", "gain_scale", fmt::format("must be in (0, {}], got {}", kMaxGainScale, s.gain_scale));
  if (s.ball && (!s.ball->p_W.allFinite() || !s.ball->v_W.allFinite()))
    throw DataError("--ball", "", "coordinates must be finite numbers");
  // Far beyond any field, positions lose the precision contact needs, and a
  // goal 20 m from a ball at 1e308 m would sit on the ball.
  const auto on_field = [](const Eigen::Vector2d& p_W) { return p_W.norm() <= kMaxFieldRadius; };
  if (s.ball && !on_field(s.ball->p_W))
    throw DataError("--ball", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                              s.ball->p_W.x(), s.ball->p_W.y(), kMaxFieldRadius));
  if (s.goal && s.goal->center_W.allFinite() && !on_field(s.goal->center_W))
    throw DataError("--goal", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                              s.goal->center_W.x(), s.goal->center_W.y(), kMaxFieldRadius));
  if (s.kick_target_W && s.kick_target_W->allFinite() && !on_field(*s.kick_target_W))
    throw DataError("--target", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                                s.kick_target_W->x(), s.kick_target_W->y(), kMaxFieldRadius));
  if (s.ball && s.ball->v_W.norm() > 30.0)
    throw DataError("--ball", "", fmt::format("speed {:.3g} m/s is not a ball on a field (at most 30)", s.ball->v_W.norm()));
  if (s.kick_target_W && !s.kick_target_W->allFinite()) throw DataError("--target", "", "must be finite");
  if (s.kick_distance && (!(*s.kick_distance > 0) || !std::isfinite(*s.kick_distance) || *s.kick_distance > 60))
    throw DataError("--distance", "", fmt::format("must be in (0, 60] m, got {}", *s.kick_distance));
  if (s.skill != ScenarioSkill::kWalk && !s.ball)
    throw DataError("scenario", "ball", "a dribble or kick needs a ball");
  if (s.skill == ScenarioSkill::kDribble && !s.goal) throw DataError("scenario", "goal", "a dribble needs a goal");
  if (s.skill == ScenarioSkill::kKick && !s.goal && !s.kick_target_W)
    throw DataError("scenario", "goal", "a kick needs a goal or a target");
  if (!(s.linger >= 0) || !std::isfinite(s.linger)) throw DataError("scenario", "linger", "must be >= 0");
  validate_footstep_skills(s);
}

}  // namespace soccerbiped
