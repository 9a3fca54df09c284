#include "soccerbiped/control/simbicon_balance.hpp"

#include <algorithm>

#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {
namespace {

// Learning rates, per step, of the landing model.
constexpr double kLeadRate = 0.5;
constexpr double kContactRatioRate = 0.3;

}  // namespace

double SimbiconBalance::feedback(const BalanceFeedbackDef& f, const BalanceInputs& in) const {
  const int axis = f.plane == BalanceFeedbackDef::Plane::kSagittal ? 0 : 1;
  const double v_ref = !f.relative_to_desired_velocity ? 0.0 : axis == 0 ? in.v_des : in.v_lateral_ref;
  return f.cd * std::clamp(in.d_C[axis], -f.d_limit, f.d_limit) +
         f.cv * std::clamp(in.v_C[axis] - v_ref, -f.v_limit, f.v_limit);
}

double SimbiconBalance::step_duration(const BalanceInputs& in, double scheduled, double skill_scale,
                                      BalanceMemory& memory) const {
  SimbiconFootstepMemory& m = memory.simbicon;
  const int sw = index_of(in.swing);
  double d0 = 0.0, v0 = 0.0;  // COM ahead of the stance ankle, and its speed, at the start [m, m/s]
  if (in.step_start) {
    // The COM covers about v·T, and the foot lands where the feedback puts it ahead of the COM.
    const Eigen::Vector3d forward_W = in.q_WCsw * Eigen::Vector3d::UnitX();
    d0 = (in.state.p_WCom - in.p_WStanceAnkle).dot(forward_W);
    v0 = std::max(0.2, in.state.v_WCom.dot(forward_W));
    m.time_scale = 1.0;
    if (in.command.footstep_C) {
      const double needed = (in.command.footstep_C->x() + m.length_bias - d0 - m.landing_lead[sw]) / v0;
      m.time_scale = std::clamp(needed / (scheduled * m.contact_time_ratio), footstep_.time_scale_min,
                                footstep_.time_scale_max);
    }
  }
  const double duration = scheduled * skill_scale * m.time_scale;
  if (in.step_start) m.predicted_step_length = d0 + v0 * duration * m.contact_time_ratio + m.landing_lead[sw];
  return duration;
}

void SimbiconBalance::place_swing(const BalanceInputs& in, BalanceMemory& memory, PoseTargets* pose) const {
  memory.footstep_target_W.reset();
  if (!in.command.footstep_C) return;
  const Eigen::Vector2d& f = *in.command.footstep_C;
  memory.footstep_target_W = in.p_WStanceAnkle + in.q_WCsw * Eigen::Vector3d(f.x(), f.y(), 0.0);
  // The learned width bias rolls the swing hip outward (about the heading
  // frame's x axis, as a skill's roll is applied).
  const double outward = in.stance == Side::kLeft ? -1.0 : 1.0;  // +y for a left swing
  Eigen::Quaterniond& hip = pose->q[legs_.hip_of(in.swing)];
  hip = Eigen::Quaterniond(Eigen::AngleAxisd(outward * memory.simbicon.width_bias / legs_.length(in.swing),
                                             Eigen::Vector3d::UnitX())) *
        hip;
}

void SimbiconBalance::touchdown(const CharacterState& state, const Touchdown& t, BalanceMemory& memory) const {
  SimbiconFootstepMemory& m = memory.simbicon;
  const Eigen::Quaterniond q_WC = heading_rotation(t.heading);
  const Eigen::Vector3d forward_W = q_WC * Eigen::Vector3d::UnitX();
  const int s_new = index_of(t.new_stance);
  const double lead = (t.p_WLanded - state.p_WCom).dot(forward_W);
  m.landing_lead[s_new] += kLeadRate * (lead - m.landing_lead[s_new]);
  if (t.planned_step_time > 0.0 && t.step_time > 0.0)
    m.contact_time_ratio +=
        kContactRatioRate * (std::clamp(t.step_time / t.planned_step_time, 0.5, 1.5) - m.contact_time_ratio);
  // The timing model's error, low-passed: learned on plain steps too, so a
  // first request is timed as well as the tenth.
  const double length = (t.p_WLanded - t.p_WOldStance).dot(forward_W);
  m.length_bias = std::clamp(m.length_bias + footstep_.length_rate * (m.predicted_step_length - length - m.length_bias),
                             -footstep_.length_bias_limit, footstep_.length_bias_limit);
  if (!memory.footstep_target_W) return;
  // The width: a per-step integrator of the sideways miss.
  const Eigen::Vector3d miss_C = q_WC.conjugate() * (*memory.footstep_target_W - t.p_WLanded);
  const double outward = t.old_stance == Side::kLeft ? -1.0 : 1.0;  // of the foot that landed: −y for the right
  m.width_bias = std::clamp(m.width_bias + footstep_.width_gain * outward * miss_C.y(), -footstep_.width_bias_limit,
                            footstep_.width_bias_limit);
}

}  // namespace soccerbiped
