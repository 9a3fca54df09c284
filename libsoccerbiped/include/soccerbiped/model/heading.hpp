#pragma once
/// @file
/// The character (heading) frame C: the pelvis's yaw about world z.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soccerbiped {

/// Yaw of an orientation about world z [rad], from its swing-twist split.
double heading_of(const Eigen::Quaterniond& q_WB);

/// The rotation about world z by `heading` [rad].
Eigen::Quaterniond heading_rotation(double heading);

/// Wraps an angle to (−π, π].
double wrap_angle(double angle);

}  // namespace soccerbiped
