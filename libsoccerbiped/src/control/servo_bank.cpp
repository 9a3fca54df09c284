#include "soccerbiped/control/servo_bank.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace soccerbiped {

ServoBank::ServoBank(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs, double dt)
    : model_(model),
      gains_(def.joint_gains),
      root_gains_(def.root_gains),
      mode_(def.pd_mode),
      sole_twist_radius_(def.sole_twist_radius),
      contact_force_(def.contact_force),
      dt_(dt),
      legs_(legs) {
  const std::size_t nj = model.joints.size();
  for (std::size_t j = 0; j < nj; ++j)
    if (model.joints[j].parent == model.root) root_children_.push_back(static_cast<int>(j));
  // Inertia of each child about its joint pivot, per child axis: the mass a
  // joint servo accelerates when the rest of the body is still.
  pivot_inertia_C_.resize(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    const BodyDef& c = model.bodies[model.joints[j].child];
    const Eigen::Vector3d r = model.joints[j].anchor_C;
    for (int k = 0; k < 3; ++k)
      pivot_inertia_C_[j][k] = c.inertia_B[k] + c.mass * (r.squaredNorm() - r[k] * r[k]);
    if (mode_ != PdMode::kExplicit) continue;
    // Check each axis the joint can move about, with that axis's scale.
    const JointDef& joint = model.joints[j];
    const JointGainsDef& g = gains_[j];
    for (int k = 0; k < joint.dof(); ++k) {
      const Eigen::Vector3d a = joint.axes[k].cwiseAbs();
      const double inertia = a.cwiseProduct(a).dot(pivot_inertia_C_[j]);
      const double kd = g.gains.kd * a.dot(g.scale) / a.sum();
      const double ratio = kd * dt_ / inertia;
      if (ratio > 1.0) {
        warnings_.push_back(fmt::format(
            "{}: joint {} axis {}: kd·dt/I = {:.2f} at dt = {} s: the explicit PD {}; use kd below {:.1f} "
            "or \"pd_mode\": \"stable\"",
            def.source, joint.name, k, ratio, dt_, ratio >= 2.0 ? "is unstable" : "rings",
            inertia / dt_ / std::max(1e-9, a.dot(g.scale) / a.sum())));
        break;
      }
    }
  }
}

ServoError ServoBank::error(int j, const CharacterState& state, const PoseTargets& pose,
                            const Eigen::Quaterniond& q_WC, const Eigen::Quaterniond& q_WCsw, Side swing) const {
  const JointDef& joint = model_.joints[j];
  const BodyState& parent = state.bodies[joint.parent];
  const BodyState& child = state.bodies[joint.child];
  ServoError e;
  if (pose.character_frame[j]) {
    const FootSide swing_foot = swing == Side::kLeft ? FootSide::kLeft : FootSide::kRight;
    const bool swing_leg = model_.bodies[joint.child].foot == swing_foot || j == legs_.hip_of(swing);
    const Eigen::Quaterniond q_des_W = (swing_leg ? q_WCsw : q_WC) * pose.q[j];
    e.e_W = rotation_error(child.q_WB, q_des_W);
    e.w_W = child.w_WB - pose.w_des_W[j];  // the heading frame turns slowly: treat it as still
  } else {
    e.e_W = parent.q_WB * rotation_error(state.joints[j].q_PC, pose.q[j]);
    e.w_W = child.w_WB - parent.w_WB - pose.w_des_W[j];
  }
  return e;
}

double ServoBank::axis_pd(int j, int k, const PdGains& gains, double error, double w) const {
  return mode_ == PdMode::kStable ? stable_pd_axis(gains, error, w, 0.0, pivot_inertia_C_[j][k], dt_)
                                  : gains.kp * error - gains.kd * w;
}

Eigen::Vector3d ServoBank::joint_torque(int j, const ServoError& error, const Eigen::Quaterniond& q_WChild,
                                        const GainScale& scale, double strength) const {
  const JointGainsDef& g = gains_[j];
  const PdGains gains{g.gains.kp * scale.kp, g.gains.kd * scale.kd};
  // Scale and limit in the child frame.
  const Eigen::Vector3d e_C = q_WChild.conjugate() * error.e_W;
  const Eigen::Vector3d w_C = q_WChild.conjugate() * error.w_W;
  Eigen::Vector3d tau_C;
  for (int k = 0; k < 3; ++k) {
    tau_C[k] = axis_pd(j, k, gains, e_C[k], w_C[k]);
    const double limit = model_.joints[j].torque_limit[0] * g.scale[k];
    tau_C[k] = std::clamp(tau_C[k] * g.scale[k] * strength, -limit, limit);
  }
  return q_WChild * tau_C;
}

Eigen::Vector3d ServoBank::root_torque(const BodyState& pelvis, const Eigen::Quaterniond& q_WP_des,
                                       double strength) const {
  const Eigen::Vector3d e_P = pelvis.q_WB.conjugate() * rotation_error(pelvis.q_WB, q_WP_des);
  const Eigen::Vector3d w_P = pelvis.q_WB.conjugate() * pelvis.w_WB;
  Eigen::Vector3d tau_P;
  for (int k = 0; k < 3; ++k)
    tau_P[k] = strength * root_gains_.scale[k] * (root_gains_.gains.kp * e_P[k] - root_gains_.gains.kd * w_P[k]);
  return pelvis.q_WB * tau_P;
}

void ServoBank::torso_through_hips(const CharacterState& state, const Eigen::Vector3d& tau_root_W, Side stance,
                                   double stance_share, Eigen::Vector3d* tau_W) const {
  // The pelvis feels −Σ τ of its child joints; make that sum equal τ_root.
  Eigen::Vector3d makeup = -tau_root_W;
  for (int j : root_children_) makeup -= tau_W[j];
  tau_W[legs_.hip_of(stance)] += stance_share * makeup;
  tau_W[legs_.hip_of(other(stance))] += (1.0 - stance_share) * makeup;
  if (sole_twist_radius_ > 0.0) {
    // No more yaw than the loaded sole can hold (a leg in the air: unbounded).
    for (int side = 0; side < 2; ++side) {
      const double f_z = state.foot_grf_W[side].z();
      if (!(f_z > contact_force_)) continue;
      double& yaw = tau_W[legs_.hip[side]].z();
      yaw = std::clamp(yaw, -sole_twist_radius_ * f_z, sole_twist_radius_ * f_z);
    }
  }
  for (int side = 0; side < 2; ++side) {
    const int j = legs_.hip[side];
    const BodyState& thigh = state.bodies[model_.joints[j].child];
    Eigen::Vector3d t_C = thigh.q_WB.conjugate() * tau_W[j];
    const double limit = model_.joints[j].torque_limit[0];
    t_C = t_C.cwiseMax(-limit).cwiseMin(limit);
    tau_W[j] = thigh.q_WB * t_C;
  }
}

}  // namespace soccerbiped
