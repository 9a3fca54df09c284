#pragma once
/// @file
/// Where in a goal mouth to send the ball. A dribbler that must line up with
/// the mouth's centre walks a loop round the ball whenever a touch knocks it
/// off that line; any point of the mouth it can reach from where it stands
/// scores as well, so it aims there, keeping a margin from the posts that
/// grows with the distance (the taps' direction scatters by a few degrees).

#include <Eigen/Core>

namespace soccerbiped {

struct AimWindow {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();  ///< the mouth's centre [m], W
  Eigen::Vector2d along_W = Eigen::Vector2d::UnitY();  ///< unit vector along the goal line, W
  double half_width = 0.0;      ///< half the mouth [m]
  double margin = 0.5;          ///< kept clear of each post at any distance [m]
  double angle_margin = 0.1;    ///< plus this much per metre from the ball [rad, as tan]
};

/// The point of the window's line to aim the ball at from `p_WBall` when the
/// walker stands at `p_WWalker`: where the ray from the walker through the
/// ball meets the line, clamped to the part of the mouth the margins leave
/// (its centre when they leave none). A ray that runs parallel to the line
/// or away from it gives the point of that part nearest the ball.
Eigen::Vector2d aim_point(const AimWindow& window, const Eigen::Vector2d& p_WWalker, const Eigen::Vector2d& p_WBall);

}  // namespace soccerbiped
