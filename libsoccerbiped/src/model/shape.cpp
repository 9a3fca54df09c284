#include "soccerbiped/model/shape.hpp"

#include <algorithm>

namespace soccerbiped {

bool shape_contains(const Shape& shape, const Eigen::Vector3d& p_B, double tolerance) {
  switch (shape.type) {
    case Shape::Type::kSphere:
      return (p_B - shape.center_B).norm() <= shape.radius + tolerance;
    case Shape::Type::kCapsule: {
      // Distance to the axis segment.
      const Eigen::Vector3d axis = shape.to_B - shape.from_B;
      const double s = std::clamp((p_B - shape.from_B).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
      return (p_B - (shape.from_B + s * axis)).norm() <= shape.radius + tolerance;
    }
    case Shape::Type::kBox:
      return ((p_B - shape.center_B).cwiseAbs() - shape.half_extents).maxCoeff() <= tolerance;
  }
  return false;
}

}  // namespace soccerbiped
