#pragma once
/// @file
/// The walk command a scenario gives at time t: its initial command, the
/// heading, speed and sideways events up to t (taken in list order), and its
/// footstep plan, which begins at the first step that starts after
/// footstep_plan_start and hands one request to each step. With an entry speed
/// (a footstep walk's plan speed) the walk slows to it over the 2 s before the
/// plan, holds it through the plan and speeds up again over 2 s after it: a
/// walker that enters or leaves a plan fast falls. After a turning plan the
/// walk keeps the plan's last heading until a heading event comes.
/// A plan step is given both relative to the stance ankle (footstep_C) and
/// fixed in the world (footstep_W, from the ankle where it landed), with the
/// plan's next step as a preview (next_footstep_W).

#include <optional>

#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/sim/scenario.hpp"

namespace soccerbiped {

/// Where the schedule is: the step count at which the footstep plan began, and when it ended.
struct ScheduleState {
  std::optional<int> plan_start_steps;
  double plan_heading = 0.0;  ///< the heading the plan starts from [rad]
  std::optional<double> plan_end_time;  ///< when the last plan step landed [s]
  double plan_end_heading = 0.0;        ///< the heading of the plan's last step [rad]
};

class CommandSchedule {
 public:
  /// `default_speed` [m/s] applies unless the scenario sets one; `plan_speed` [m/s], if any, is the entry speed.
  CommandSchedule(const Scenario& scenario, double default_speed, std::optional<double> plan_speed = std::nullopt);

  /// The command for time t [s] and the walk's status. `state` records when
  /// the plan began and ended (the only things that depend on the past).
  WalkCommand command(double t, const GaitStatus& gait, ScheduleState& state) const;
  /// The plan entry the step under way asks for, if any.
  std::optional<int> plan_index(const GaitStatus& gait, const ScheduleState& state) const;

 private:
  /// Plan step i in the world: from where the stance ankle landed, in the plan's frame.
  void place_in_world(int i, const GaitStatus& gait, const ScheduleState& state, WalkCommand* c) const;
  /// Plan step i taken from a stance ankle at `from_W` [m] on side `stance`.
  FootstepTarget plan_step_in_world(int i, const Eigen::Vector2d& from_W, Side stance, const ScheduleState& state) const;
  void begin_or_end_plan(double t, const GaitStatus& gait, ScheduleState& state) const;
  void pace_for_plan(double t, const ScheduleState& state, WalkCommand* c) const;

  const Scenario* scenario_;
  WalkCommand initial_;
  std::optional<double> plan_speed_;
};

}  // namespace soccerbiped
