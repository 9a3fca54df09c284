#include "soccerbiped/control/steering.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {
namespace {

double interpolate_schedule(const std::vector<SpeedPoint>& s, double speed, double SpeedPoint::*field,
                            double fallback) {
  if (s.empty()) return fallback;
  if (speed <= s.front().speed) return s.front().*field;
  if (speed >= s.back().speed) return s.back().*field;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (speed <= s[i].speed) {
      const double u = (speed - s[i - 1].speed) / (s[i].speed - s[i - 1].speed);
      return (1 - u) * s[i - 1].*field + u * s[i].*field;
    }
  }
  return s.back().*field;
}

}  // namespace

HeadingFrames Steering::update_heading(double heading, const WalkCommand& command, SteeringMemory& m) const {
  if (!m.heading_initialised) {
    m.heading_reference = heading;
    m.heading_initialised = true;
  }
  const double max_turn = def_.heading_rate * dt_;
  m.heading_reference = wrap_angle(
      m.heading_reference + std::clamp(wrap_angle(command.heading - m.heading_reference), -max_turn, max_turn));
  HeadingFrames f;
  f.heading = heading;
  f.q_WC = heading_rotation(heading);
  const double lead =
      std::clamp(wrap_angle(m.heading_reference - heading), -def_.swing_frame_lead, def_.swing_frame_lead);
  f.q_WCsw = heading_rotation(heading + lead);
  return f;
}

double Steering::desired_velocity(const WalkCommand& command, SteeringMemory& m) const {
  m.v_des = interpolate_schedule(def_.schedule, command.speed, &SpeedPoint::v_des, command.speed) + m.speed_correction;
  return m.v_des;
}

double Steering::duration_scale(double speed) const {
  return interpolate_schedule(def_.schedule, speed, &SpeedPoint::duration_scale, 1.0);
}

void Steering::end_step(const CharacterState& state, double facing, const WalkCommand& command,
                        const FinishedStep& step, SteeringMemory& m) const {
  // After the start-up steps.
  if (step.steps_taken < 2 || !(step.time > 0.0)) return;
  // Judge the step along where the pelvis faces: measured along the
  // reference, a walker that lags a fast heading change would see "too
  // slow" and speed up, which makes turning harder still.
  const Eigen::Vector3d forward_W = heading_rotation(facing) * Eigen::Vector3d::UnitX();
  const double measured = (state.p_WCom - step.p_WComStart).dot(forward_W) / step.time;
  m.speed_correction = std::clamp(m.speed_correction + def_.speed_gain * (command.speed - measured),
                                  -def_.speed_correction_limit, def_.speed_correction_limit);
  // Sideways: the same per-step correction. Left and right steps move the
  // COM oppositely, so judge the pair: average this step with the last.
  const Eigen::Vector3d left_W = heading_rotation(facing) * Eigen::Vector3d::UnitY();
  const double lateral = (state.p_WCom - step.p_WComStart).dot(left_W) / step.time;
  const double pair = 0.5 * (lateral + m.last_step_lateral);
  m.last_step_lateral = lateral;
  // While turning, the COM path curves away from the heading: that is no
  // sideways error, and integrating it would make the walker drift sideways
  // once the turn ends. Hold the correction and let it fade.
  const bool turning = std::abs(wrap_angle(facing - step.heading_start)) > 0.12;
  if (turning)
    m.lateral_correction *= 0.5;
  // Footsteps are placed relative to the stance foot, so a sideways drift
  // would show in every one of them: hold the sideways speed at zero then too.
  else if (command.lateral_speed != 0.0 || m.lateral_correction != 0.0 || command.footstep_C)
    m.lateral_correction =
        std::clamp(m.lateral_correction + def_.lateral_gain * (command.lateral_speed - pair),
                   -def_.lateral_correction_limit, def_.lateral_correction_limit);
}

}  // namespace soccerbiped
