#include "soccerbiped/model/heading.hpp"

#include <cmath>

namespace soccerbiped {

double heading_of(const Eigen::Quaterniond& q) {
  // The twist about z of q is (w, 0, 0, z) normalised; its angle is 2·atan2(z, w).
  return wrap_angle(2.0 * std::atan2(q.z(), q.w()));
}

Eigen::Quaterniond heading_rotation(double heading) {
  return Eigen::Quaterniond(std::cos(0.5 * heading), 0.0, 0.0, std::sin(0.5 * heading));
}

double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace soccerbiped
