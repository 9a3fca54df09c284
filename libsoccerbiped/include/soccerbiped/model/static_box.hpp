#pragma once
/// @file
/// A static box collider (goal posts, crossbar, walls).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soccerbiped {

struct StaticBox {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();             ///< [m]
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.5);  ///< along the box axes [m]
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();        ///< orientation
};

}  // namespace soccerbiped
