#include "soccerbiped/soccer/aim_window.hpp"

#include <algorithm>
#include <cmath>

namespace soccerbiped {

Eigen::Vector2d aim_point(const AimWindow& window, const Eigen::Vector2d& p_WWalker, const Eigen::Vector2d& p_WBall) {
  const Eigen::Vector2d& a = window.along_W;
  const Eigen::Vector2d normal(a.y(), -a.x());  // either side: only its line matters
  const double distance = std::abs((window.center_W - p_WBall).dot(normal));
  const double reach =
      std::max(0.0, window.half_width - window.margin - window.angle_margin * distance);
  const double ball_along = (p_WBall - window.center_W).dot(a);
  const Eigen::Vector2d ray = p_WBall - p_WWalker;
  const double toward = ray.dot(normal) * (window.center_W - p_WBall).dot(normal);  // > 0: ray heads for the line
  const double s = toward > 1e-9 ? ball_along + ray.dot(a) * distance / std::abs(ray.dot(normal)) : ball_along;
  return window.center_W + std::clamp(s, -reach, reach) * a;
}

}  // namespace soccerbiped
