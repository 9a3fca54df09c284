#include "soccerbiped/control/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace soccerbiped {

PathState min_jerk_step(const PathState& from, const Eigen::Vector3d& p_end, const Eigen::Vector3d& v_end,
                        double duration, double dt) {
  if (!(duration > dt)) return PathState{p_end, v_end, Eigen::Vector3d::Zero()};
  const double D = duration, D2 = D * D, D3 = D2 * D, D4 = D3 * D, D5 = D4 * D;
  const Eigen::Vector3d dp = p_end - from.p;
  // p(s) = p0 + v0·s + a0/2·s² + c3·s³ + c4·s⁴ + c5·s⁵, ending at (p_end, v_end, 0).
  const Eigen::Vector3d c3 = (20.0 * dp - (8.0 * v_end + 12.0 * from.v) * D - 3.0 * from.a * D2) / (2.0 * D3);
  const Eigen::Vector3d c4 = (-30.0 * dp + (14.0 * v_end + 16.0 * from.v) * D + 3.0 * from.a * D2) / (2.0 * D4);
  const Eigen::Vector3d c5 = (12.0 * dp - 6.0 * (v_end + from.v) * D - from.a * D2) / (2.0 * D5);
  const double s = dt, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  PathState out;
  out.p = from.p + from.v * s + 0.5 * from.a * s2 + c3 * s3 + c4 * s4 + c5 * s5;
  out.v = from.v + from.a * s + 3.0 * c3 * s2 + 4.0 * c4 * s3 + 5.0 * c5 * s4;
  out.a = from.a + 6.0 * c3 * s + 12.0 * c4 * s2 + 20.0 * c5 * s3;
  return out;
}

double swing_height(double s, double clearance, double shape) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return clearance * std::sin(M_PI * std::pow(s, shape));
}

double swing_height_rate(double s, double clearance, double shape) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double sk = std::pow(std::max(s, 0.02), shape);  // the rate is unbounded at s = 0
  return clearance * M_PI * std::cos(M_PI * sk) * shape * sk / std::max(s, 0.02);
}

}  // namespace soccerbiped
