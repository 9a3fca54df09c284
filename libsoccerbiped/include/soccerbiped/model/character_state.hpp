#pragma once
/// @file
/// A snapshot of one character, everything a controller reads.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/model/contact_forces.hpp"

namespace soccerbiped {

struct CharacterModel;

/// World pose and twist of one body (at its centre of mass).
struct BodyState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();             ///< COM position [m], W
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();   ///< orientation
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();             ///< COM velocity [m/s], W
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();             ///< angular velocity [rad/s], W
  ContactForces contact;                                      ///< during the last step
};

/// Relative state of one joint: child C with respect to parent P.
struct JointState {
  Eigen::Quaterniond q_PC = Eigen::Quaterniond::Identity();   ///< R_WC = R_WP · R_PC
  Eigen::Vector3d w_PC_P = Eigen::Vector3d::Zero();           ///< ω_WC − ω_WP, in P [rad/s]
  Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();         ///< joint point (on the parent) [m], W
};

/// Snapshot of a character after a step. Sizes follow the model.
struct CharacterState {
  double time = 0.0;                                          ///< simulated time [s]
  std::vector<BodyState> bodies;                              ///< model body order
  std::vector<JointState> joints;                             ///< model joint order
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();           ///< whole-body COM [m], W
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();           ///< COM velocity [m/s], W
  /// Ground reaction force on each foot (foot plus toes) [N], W. Index 0 left, 1 right.
  std::array<Eigen::Vector3d, 2> foot_grf_W{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  /// Size the vectors for `model` (allocates; call once, not per step).
  void resize_for(const CharacterModel& model);
};

/// Fill everything derived from the bodies' poses, twists and contacts: joint
/// relative states, COM, foot forces. Backends fill `bodies` and call this, so
/// every backend derives these quantities the same way. No allocation once sized.
void complete_character_state(const CharacterModel& model, CharacterState* state);

/// Recomputes foot_grf_W from the bodies' ground forces (a part of
/// complete_character_state, for a ground force added afterwards).
void sum_foot_forces(const CharacterModel& model, CharacterState* state);

}  // namespace soccerbiped
