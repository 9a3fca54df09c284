#include "soccerbiped/soccer/ball_prediction.hpp"

#include <algorithm>

namespace soccerbiped {

double rolling_deceleration(const BallParams& params, double gravity) {
  return params.rolling_resistance * gravity / (params.radius * (1.0 + params.inertia_factor));
}

Eigen::Vector2d predict_rolling_ball(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W, const BallParams& params,
                                     double t) {
  const double speed = v_W.norm();
  const double a = rolling_deceleration(params);
  if (speed < 1e-9 || t <= 0.0) return p_W;
  const double t_stop = a > 0 ? speed / a : t;
  const double tt = std::min(t, t_stop);
  const double travelled = speed * tt - 0.5 * a * tt * tt;
  return p_W + v_W / speed * travelled;
}

Eigen::Vector2d rolling_velocity_after_slip(const Eigen::Vector2d& v_W, const Eigen::Vector3d& w_W,
                                            const BallParams& params) {
  const double k = params.inertia_factor;
  const Eigen::Vector2d w_cross_z(w_W.y(), -w_W.x());  // (ω × ẑ), horizontal
  return (v_W + k * params.radius * w_cross_z) / (1.0 + k);
}

Eigen::Vector2d predict_sliding_ball(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W, const Eigen::Vector3d& w_W,
                                     const BallParams& params, double slide_deceleration, double t) {
  if (slide_deceleration <= 0.0 || t <= 0.0) return predict_rolling_ball(p_W, v_W, params, t);
  const Eigen::Vector2d v_roll = rolling_velocity_after_slip(v_W, w_W, params);
  const Eigen::Vector2d change = v_roll - v_W;
  const double t_slide = change.norm() / slide_deceleration;
  if (t >= t_slide) {
    // Slid at a constant deceleration (the mean of the two velocities), then rolls.
    return predict_rolling_ball(p_W + 0.5 * (v_W + v_roll) * t_slide, v_roll, params, t - t_slide);
  }
  return p_W + v_W * t + 0.5 * (change / t_slide) * t * t;
}

double rolling_stop_distance(double speed, const BallParams& params) {
  const double a = rolling_deceleration(params);
  return a > 0 ? speed * speed / (2.0 * a) : 1e9;
}

Intercept intercept_rolling_ball(const Eigen::Vector2d& p_ball_W, const Eigen::Vector2d& v_ball_W,
                                 const BallParams& params, const Eigen::Vector2d& p_walker_W, double walker_speed,
                                 double horizon) {
  constexpr double kStep = 0.05;
  Intercept out;
  for (double t = 0.0; t <= horizon; t += kStep) {
    out.time = t;
    out.p_W = predict_rolling_ball(p_ball_W, v_ball_W, params, t);
    if ((out.p_W - p_walker_W).norm() <= walker_speed * t) return out;
  }
  return out;
}

}  // namespace soccerbiped
