#pragma once
// Small hand-made models and helpers for the contract tests.

#include <vector>

#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/control/pd_servo.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped::testing {

/// Two boxes joined by a hinge about +y whose anchor is at both centres of
/// mass, so a joint torque spins each body about its own COM.
/// Parent inertia (0.3, 0.2, 0.4), child (0.05, 0.1, 0.08) [kg·m²].
CharacterModel two_body_hinge_model();

/// A single free body (a 2 kg box).
CharacterModel single_body_model();

/// The default character with every hinge and universal coordinate at the
/// middle of its limits and the ball joints at zero (nothing touches a stop).
CharacterPose mid_range_pose(const CharacterModel& model);

/// Per-joint gains that hold the biped as a statue at dt = 1/2000 s: stiff hips,
/// knees, waist and ankles (2 ankles must out-stiff m·g·h), small kd on the
/// light feet and toes, whose explicit-PD limit is kd·dt/I < 2.
std::vector<PdGains> holding_gains(const CharacterModel& model);

/// A plain quaternion PD torque in the parent frame [N·m]:
/// kp·log(q_PC_des·q_PC⁻¹) − kd·ω_PC_P (what the tests hold poses with; the
/// walk's own servos are ServoBank's).
Eigen::Vector3d hold_pd_torque(const PdGains& gains, const Eigen::Quaterniond& q_PC, const Eigen::Vector3d& w_PC_P,
                               const Eigen::Quaterniond& q_PC_des);

/// PD torques [N·m], W, holding `target` (joint coordinates), one per joint.
void hold_pose_torques(const CharacterModel& model, const CharacterState& state,
                       const CharacterPose& target, const std::vector<PdGains>& gains,
                       std::vector<Eigen::Vector3d>* tau_W);

}  // namespace soccerbiped::testing
