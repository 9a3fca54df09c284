#pragma once
/// @file
/// Contact forces on one body, split by what it touches.

#include <Eigen/Core>

namespace soccerbiped {

/// Total contact force on one body during the last step, by the kind of object
/// on the other side. [N], world frame. "other" is any other dynamic body
/// (another character) or a static box (goal posts).
struct ContactForces {
  Eigen::Vector3d from_ground_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d from_ball_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d from_other_W = Eigen::Vector3d::Zero();
  bool touches_ground = false;
  bool touches_ball = false;
  bool touches_other = false;

  void clear() { *this = ContactForces{}; }
};

}  // namespace soccerbiped
