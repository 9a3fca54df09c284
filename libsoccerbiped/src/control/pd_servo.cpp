#include "soccerbiped/control/pd_servo.hpp"

#include <cmath>

namespace soccerbiped {

Eigen::Vector3d rotation_error(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to) {
  Eigen::Quaterniond e = to * from.conjugate();
  if (e.w() < 0) e.coeffs() = -e.coeffs();  // the short way round
  const double s = e.vec().norm();
  if (s < 1e-12) return 2.0 * e.vec();      // small-angle limit
  return (2.0 * std::atan2(s, e.w()) / s) * e.vec();
}


}  // namespace soccerbiped

namespace soccerbiped {

double stable_pd_axis(const PdGains& g, double error, double w, double w_des, double inertia,
                      double dt) {
  const double numerator = g.kp * error + g.kd * (w_des - w) - g.kp * dt * w;
  return numerator / (1.0 + (g.kd + g.kp * dt) * dt / inertia);
}

}  // namespace soccerbiped
