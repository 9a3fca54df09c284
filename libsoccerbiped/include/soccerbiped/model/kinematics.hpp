#pragma once
/// @file
/// Forward kinematics of a character pose and the joint-coordinate maps.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

/// R_PC of joint `joint` at coordinates `coordinates` (see CharacterPose).
Eigen::Quaterniond joint_rotation(const JointDef& joint, const Eigen::Vector3d& coordinates);

/// Angles (θ0, θ1, θ2) of R_PC = R(a0, θ0)·R(a1, θ1)·R(a2, θ2) about the joint's
/// axes (a right-handed basis for every joint type): the coordinates the limits
/// bound. For a hinge θ0 is its angle, for a universal (θ0, θ1); exact for
/// |θ1| < π/2 and for rotations the joint can make.
Eigen::Vector3d joint_angles(const JointDef& joint, const Eigen::Quaterniond& q_PC);

/// Angle [rad] of a rotation about +y (the knees' hinge axis, flexion positive),
/// read without building the joint's basis: for targets and states known to be
/// pure y rotations.
double y_hinge_angle(const Eigen::Quaterniond& q_PC);

/// World pose of every body of `model` in `pose`.
struct BodyPose {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};
std::vector<BodyPose> forward_kinematics(const CharacterModel& model, const CharacterPose& pose);

/// Centre of mass of `model` in `pose` [m], W.
Eigen::Vector3d center_of_mass(const CharacterModel& model, const std::vector<BodyPose>& poses);

/// Gravity stiffness m·g·h of what joint `joint` holds up, in the zero pose
/// [N·m/rad]: m is the mass of the child and everything below it in the tree,
/// h the height of their centre of mass above the joint, `g` the gravity
/// [m/s²]. Zero when they hang (h ≤ 0). A servo keeping that load upright
/// needs a stiffness above it; the margin decides how soft it may be.
double gravity_stiffness(const CharacterModel& model, int joint, double g);

}  // namespace soccerbiped
