#pragma once
/// @file
/// The one bank of PD servos the walk runs: a servo per joint (quaternion
/// error, per child axis: gain scale, torque limit, explicit or stable PD) and
/// the virtual torso, a PD on the pelvis realised through the hips.
///
///   τ_C[k] = clamp(s_k·σ·PD_k(e_C[k], ω_C[k]), ±s_k·τ_max)    (child axes)
///   PD_k  = kp·e − kd·ω  (explicit)  or  stable_pd_axis (implicit damping)
/// with s_k the joint's axis scale and σ the trajectory's strength.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/pose_targets.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

/// A servo's error: orientation error, and the angular velocity it damps
/// (measured minus the target's) [rad, rad/s], W.
struct ServoError {
  Eigen::Vector3d e_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
};

class ServoBank {
 public:
  /// Binds the gains of `def` to `model` at time step `dt` [s]; collects a
  /// warning for every explicit servo whose kd·dt/I makes it ring or blow up.
  ServoBank(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs, double dt);

  /// Joint j's error against its target: relative to the parent, or (a
  /// heading-frame target) the child's orientation against q_WC·q, where the
  /// swing leg's frame q_WCsw leads the heading in a turn.
  ServoError error(int joint, const CharacterState& state, const PoseTargets& pose, const Eigen::Quaterniond& q_WC,
                   const Eigen::Quaterniond& q_WCsw, Side swing) const;
  /// Joint j's servo torque [N·m], W (+ on the child), for `error`, with its
  /// gains scaled by `scale` and its torque by `strength`.
  Eigen::Vector3d joint_torque(int joint, const ServoError& error, const Eigen::Quaterniond& q_WChild,
                               const GainScale& scale, double strength) const;
  /// The virtual torso's torque on the pelvis [N·m], W, toward q_WP_des.
  Eigen::Vector3d root_torque(const BodyState& pelvis, const Eigen::Quaterniond& q_WP_des, double strength) const;
  /// Makes the pelvis feel τ_root: the hips take −τ_root − Σ τ of the root's
  /// other child joints, split by the feet's vertical load (stance share
  /// f_st/(f_st + f_sw)), then each hip is limited per thigh axis.
  void torso_through_hips(const CharacterState& state, const Eigen::Vector3d& tau_root_W, Side stance,
                          double stance_share, Eigen::Vector3d* tau_W) const;

  /// The PD law along one child axis [N·m] (before scale, strength and limit).
  double axis_pd(int joint, int axis, const PdGains& gains, double error, double w) const;
  /// Child inertia about the joint pivot along child axis k [kg·m²].
  double pivot_inertia(int joint, int axis) const { return pivot_inertia_C_[joint][axis]; }

  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  CharacterModel model_;
  std::vector<JointGainsDef> gains_;   // per joint
  JointGainsDef root_gains_;
  PdMode mode_;
  double sole_twist_radius_;  // [m], WalkControllerDef::sole_twist_radius
  double contact_force_;      // a sole carries load above this [N]
  double dt_;
  LegJoints legs_;
  std::vector<int> root_children_;                // joints whose parent is the root
  std::vector<Eigen::Vector3d> pivot_inertia_C_;  // per joint, child axes
  std::vector<std::string> warnings_;
};

}  // namespace soccerbiped
