#pragma once
/// @file
/// The pose the servos track in one tick: a target orientation, frame,
/// strength and gain scale per joint, and the virtual torso's target.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/walk_command.hpp"

namespace soccerbiped {

struct PoseTargets {
  /// Per joint: R_PC_des relative to the parent, or (character_frame) the
  /// child's orientation in the heading frame.
  std::vector<Eigen::Quaterniond> q;
  std::vector<bool> character_frame;   ///< per joint
  std::vector<double> strength;        ///< per joint: torque multiplier [1]
  std::vector<GainScale> gain_scale;   ///< per joint: on the joint's gains [1]
  /// Per joint: the angular velocity the servo damps toward [rad/s], W: the
  /// child's (heading-frame targets) or the child's relative to its parent.
  std::vector<Eigen::Vector3d> w_des_W;
  /// Per joint: a torque added to the servo's [N·m], W (+ on the child).
  std::vector<Eigen::Vector3d> tau_ff_W;
  Eigen::Quaterniond q_root_C = Eigen::Quaterniond::Identity();  ///< pelvis target, heading frame
  double root_strength = 1.0;          ///< [1]

  /// Sizes for `joints` joints (allocates; once).
  void resize(int joints);
  /// Every joint at identity relative to its parent, strength and gains 1,
  /// no velocity target, no feed-forward. No allocation.
  void reset();
};

}  // namespace soccerbiped
