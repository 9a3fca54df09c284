#pragma once
/// @file
/// Two-link inverse kinematics of a leg (ball hip, hinge knee): the thigh
/// orientation and knee angle that put the ankle at a point, knee forward.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

/// Zero-pose leg segments. The thigh must hang along −z of its frame and the
/// knee must bend about +y (checked by `leg_geometry`).
struct LegGeometry {
  double thigh = 0.0;                                 ///< hip to knee [m]
  Eigen::Vector3d shank_S = Eigen::Vector3d::Zero();  ///< knee to ankle in the shank frame [m]
};

/// Reads the leg of `hip` → `knee` → `ankle` from the model; throws DataError
/// (source "leg ik") if the leg is not of the supported shape.
LegGeometry leg_geometry(const CharacterModel& model, int hip, int knee, int ankle);

struct LegIkSolution {
  Eigen::Quaterniond q_FT = Eigen::Quaterniond::Identity();  ///< thigh orientation in frame F
  double knee = 0.0;       ///< knee angle [rad], positive = flexion
  bool reachable = true;   ///< false if the target was clamped to the leg's reach
};

/// Solves for the ankle at `p_HA_F` (hip joint to ankle joint, in a frame F
/// whose +y is the direction the knee axis should take, e.g. the character
/// frame's left). The knee bends forward (+x of F).
LegIkSolution solve_leg_ik(const LegGeometry& leg, const Eigen::Vector3d& p_HA_F);

}  // namespace soccerbiped
