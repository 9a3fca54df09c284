#pragma once
/// @file
/// A foot's contact with the ball that no kick, tap or touch had planned: the
/// walker met the ball on its way (the dribble's falls often begin so).

#include <Eigen/Core>

#include "soccerbiped/control/side.hpp"

namespace soccerbiped {

/// Contacts closer in time than this are one touch [s] (contact flickers as the ball rolls off the foot).
constexpr double kBallContactGap = 0.05;

struct BallContact {
  double time = 0.0;                                  ///< the contact began [s]
  Side leg = Side::kRight;                            ///< the leg that met the ball
  double foot_speed = 0.0;                            ///< its toe body's speed then [m/s]
  Eigen::Vector3d p_WBall = Eigen::Vector3d::Zero();  ///< the ball's centre then [m], W
};

}  // namespace soccerbiped
