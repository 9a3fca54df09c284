#pragma once
/// @file
/// Proportional-derivative joint servo on relative orientations.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soccerbiped {

/// Gains of one joint servo.
struct PdGains {
  double kp = 300.0;  ///< [N·m/rad]
  double kd = 30.0;   ///< [N·m·s/rad]
};

/// Rotation vector of the shortest rotation taking `from` to `to`, in the
/// frame both are expressed in: log(to · from⁻¹) [rad].
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to);

/// Quaternion PD torque in the parent frame P [N·m]:
///   τ_P = kp · log(q_PC_des · q_PC⁻¹) + kd · (ω_des_P − ω_PC_P).
/// Applied +τ on the child and −τ on the parent (World::add_joint_torques,
/// after rotating to W), it drives the child toward q_PC_des.
Eigen::Vector3d pd_torque(const PdGains& gains, const Eigen::Quaterniond& q_PC,
                          const Eigen::Vector3d& w_PC_P, const Eigen::Quaterniond& q_PC_des,
                          const Eigen::Vector3d& w_PC_des_P = Eigen::Vector3d::Zero());

}  // namespace soccerbiped
