#include "soccerbiped/sim/command_schedule.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace soccerbiped {
namespace {

// The value of the last event at or before t, taking events in list order
// (an event waits for every earlier one).
template <typename Event, typename Value>
double latest(const std::vector<Event>& events, double t, double initial, Value value) {
  double v = initial;
  for (const Event& e : events) {
    if (e.time > t) break;
    v = value(e);
  }
  return v;
}

}  // namespace

// The walk slows to the plan's entry speed over this long before the plan begins [s].
constexpr double kPlanEntryRamp = 2.0;

CommandSchedule::CommandSchedule(const Scenario& scenario, double default_speed, std::optional<double> plan_speed)
    : scenario_(&scenario), initial_(scenario.command), plan_speed_(plan_speed) {
  initial_.speed = scenario.speed ? *scenario.speed : default_speed;
}

std::optional<int> CommandSchedule::plan_index(const GaitStatus& gait, const ScheduleState& state) const {
  if (!state.plan_start_steps) return std::nullopt;
  const int i = gait.steps_taken - *state.plan_start_steps;
  if (i >= static_cast<int>(scenario_->footstep_plan.size())) return std::nullopt;
  return i;
}

FootstepTarget CommandSchedule::plan_step_in_world(int i, const Eigen::Vector2d& from_W, Side stance,
                                                  const ScheduleState& state) const {
  const Scenario& s = *scenario_;
  const auto turn_of = [&](int k) { return k < static_cast<int>(s.footstep_turns.size()) ? s.footstep_turns[k] : 0.0; };
  double before = state.plan_heading;  // the stance foot's frame: the plan's heading after the steps before i
  for (int k = 0; k < i; ++k) before += turn_of(k);
  const double mid = before + 0.5 * turn_of(i);
  // Plans give the width toward the swing side.
  const double outward = stance == Side::kLeft ? -1.0 : 1.0;
  const Eigen::Vector2d step(s.footstep_plan[i].x(), outward * s.footstep_plan[i].y());
  return FootstepTarget{from_W + Eigen::Rotation2Dd(mid) * step, before + turn_of(i), std::nullopt};
}

void CommandSchedule::place_in_world(int i, const GaitStatus& gait, const ScheduleState& state, WalkCommand* c) const {
  const Scenario& s = *scenario_;
  c->footstep_W = plan_step_in_world(i, gait.last_footstep_W.head<2>(), gait.stance, state);
  // The step after it, from where this one is asked to land: the walk aims
  // the DCM at touch-down for it.
  if (i + 1 < static_cast<int>(s.footstep_plan.size()))
    c->next_footstep_W = plan_step_in_world(i + 1, c->footstep_W->p_W, other(gait.stance), state);
  if (!s.footstep_turns.empty()) c->heading = c->footstep_W->yaw;
}

void CommandSchedule::begin_or_end_plan(double t, const GaitStatus& gait, ScheduleState& state) const {
  const Scenario& s = *scenario_;
  // The plan begins at the start of a step (not the first).
  if (!state.plan_start_steps && !s.footstep_plan.empty() && t >= s.footstep_plan_start && gait.phase < 0.05 &&
      gait.steps_taken > 0) {
    state.plan_start_steps = gait.steps_taken;
    state.plan_heading = gait.heading_reference;
  }
  if (state.plan_start_steps && !state.plan_end_time && !plan_index(gait, state)) {
    state.plan_end_time = t;
    state.plan_end_heading = state.plan_heading;
    for (double turn : s.footstep_turns) state.plan_end_heading += turn;
  }
}

// A footstep walk slows to the plan speed over the ramp before the plan, holds
// it through the plan and takes as long to speed up again after it.
void CommandSchedule::pace_for_plan(double t, const ScheduleState& state, WalkCommand* c) const {
  const Scenario& s = *scenario_;
  if (!plan_speed_ || s.footstep_plan.empty() || c->speed <= *plan_speed_) return;
  double u = std::clamp((t - (s.footstep_plan_start - kPlanEntryRamp)) / kPlanEntryRamp, 0.0, 1.0);
  if (state.plan_end_time) u = 1.0 - std::clamp((t - *state.plan_end_time) / kPlanEntryRamp, 0.0, 1.0);
  c->speed += u * (*plan_speed_ - c->speed);
}

WalkCommand CommandSchedule::command(double t, const GaitStatus& gait, ScheduleState& state) const {
  const Scenario& s = *scenario_;
  WalkCommand c = initial_;
  const auto newest_heading = std::find_if(s.headings.rbegin(), s.headings.rend(),
                                           [&](const HeadingEvent& e) { return e.time <= t; });
  c.heading = latest(s.headings, t, c.heading, [](const HeadingEvent& e) { return e.heading; });
  c.speed = latest(s.speeds, t, c.speed, [](const SpeedEvent& e) { return e.speed; });
  c.lateral_speed = latest(s.lateral_speeds, t, c.lateral_speed, [](const LateralEvent& e) { return e.lateral_speed; });
  begin_or_end_plan(t, gait, state);
  pace_for_plan(t, state, &c);
  if (!state.plan_start_steps) return c;
  c.footstep_C.reset();
  if (const std::optional<int> i = plan_index(gait, state)) {
    // Plans give the width toward the swing side; the command is in the heading frame.
    const Eigen::Vector2d& f = s.footstep_plan[*i];
    const double outward = gait.stance == Side::kLeft ? -1.0 : 1.0;
    c.footstep_C = Eigen::Vector2d(f.x(), outward * f.y());
    place_in_world(*i, gait, state, &c);
  } else if (!s.footstep_turns.empty() &&
             (newest_heading == s.headings.rend() || newest_heading->time <= *state.plan_end_time)) {
    c.heading = state.plan_end_heading;  // a turning plan leaves the walker facing its last step's way
  }
  return c;
}

}  // namespace soccerbiped
