#pragma once
/// @file
/// Where a rolling ball will be: the same rolling-resistance law the world
/// applies (ball.hpp), used to intercept a moving ball.

#include <Eigen/Core>

#include "soccerbiped/model/ball.hpp"

namespace soccerbiped {

/// Deceleration of a ball rolling without slip under rolling resistance [m/s²]:
/// ρ·g / (r·(1 + k)) with I = k·m·r² (0.535 m/s² for the default ball).
double rolling_deceleration(const BallParams& params, double gravity = 9.8);

/// Ground position of a ball after `t` [s] [m], W, rolling from `p_W` with
/// horizontal velocity `v_W` and coming to rest (it never turns back).
Eigen::Vector2d predict_rolling_ball(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W, const BallParams& params,
                                     double t);

/// Horizontal velocity a ball sliding on the ground will roll at once the
/// slip is gone [m/s], W: friction at the contact keeps the angular momentum
/// about the contact point, so v_roll = (v + k·r·(ω × ẑ)) / (1 + k) with
/// I = k·m·r² (backspin lowers it, topspin raises it; a rolling ball keeps v).
Eigen::Vector2d rolling_velocity_after_slip(const Eigen::Vector2d& v_W, const Eigen::Vector3d& w_W,
                                            const BallParams& params);

/// Ground position of a ball that may still slide after `t` [s] [m], W: its
/// velocity runs at `slide_deceleration` [m/s²] straight to the rolling
/// velocity after the slip, then it rolls as predict_rolling_ball. A touched
/// ball leaves sliding with backspin and keeps about half its speed; taken as
/// rolling it is predicted too far. slide_deceleration <= 0: taken as rolling.
Eigen::Vector2d predict_sliding_ball(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W, const Eigen::Vector3d& w_W,
                                     const BallParams& params, double slide_deceleration, double t);

/// Distance a rolling ball still travels before it stops [m].
double rolling_stop_distance(double speed, const BallParams& params);

struct Intercept {
  double time = 0.0;                              ///< from now [s]
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< where the ball will be [m], W
};

/// The earliest time a walker at `p_walker_W` moving at `walker_speed` [m/s]
/// can reach the predicted ball (up to `horizon` [s]; beyond it the ball's
/// position at the horizon). Monotone search at 0.05 s resolution; no allocation.
Intercept intercept_rolling_ball(const Eigen::Vector2d& p_ball_W, const Eigen::Vector2d& v_ball_W,
                                 const BallParams& params, const Eigen::Vector2d& p_walker_W, double walker_speed,
                                 double horizon = 10.0);

}  // namespace soccerbiped
