#pragma once
/// @file
/// Collision shapes attached to a body, in that body's frame.

#include <Eigen/Core>

namespace soccerbiped {

/// A collision primitive. All coordinates are in the owning body's frame B,
/// whose origin is the body's centre of mass. Units: metres.
struct Shape {
  enum class Type { kSphere, kCapsule, kBox };

  Type type = Type::kSphere;
  /// Sphere: centre. Box: centre (the midpoint of min and max). Capsule: the
  /// midpoint of its segment. [m], frame B.
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();
  /// Sphere and capsule radius [m]; unused for boxes.
  double radius = 0.0;
  /// Capsule: the two end points of the axis segment (hemisphere centres). [m], B.
  Eigen::Vector3d from_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_B = Eigen::Vector3d::Zero();
  /// Box half-extents along the body axes [m] (boxes are axis-aligned in B).
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

/// Whether p_B [m], B, lies in the shape or within `tolerance` [m] of it.
bool shape_contains(const Shape& shape, const Eigen::Vector3d& p_B, double tolerance);

}  // namespace soccerbiped
