#include "soccerbiped/model/ball.hpp"

#include <algorithm>

namespace soccerbiped {

Eigen::Vector3d rolling_angular_velocity(const Eigen::Vector3d& v_W, double radius) {
  // No slip at the contact point: v + ω × (−r ẑ) = 0  ⇒  ω = ẑ × v / r.
  return Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(v_W.x(), v_W.y(), 0.0)) / radius;
}

Eigen::Vector3d rolling_resistance_torque(const BallParams& params, const Eigen::Vector3d& w_W,
                                          double normal_force, double dt) {
  const Eigen::Vector3d w_h(w_W.x(), w_W.y(), 0.0);
  const double w_norm = w_h.norm();
  if (normal_force <= 0.0 || w_norm <= 0.0 || dt <= 0.0) return Eigen::Vector3d::Zero();
  // While rolling, the ball turns about its contact point: inertia I + m r².
  const double i_contact = params.inertia() + params.mass * params.radius * params.radius;
  const double tau_max = params.rolling_resistance * normal_force;
  const double tau_stop = i_contact * w_norm / dt;  // the torque that stops it in one step
  return -std::min(tau_max, tau_stop) * (w_h / w_norm);
}

}  // namespace soccerbiped
