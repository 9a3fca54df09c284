#pragma once
/// @file
/// Where on the ball to strike (which "segment of the ball"): striking
/// the ball right of its centre sends it left of the foot's direction, and the
/// reverse. Measured on this biped: about 5.4 rad of deflection
/// per metre of contact offset beyond ±1.5 cm, weaker near the centre.

#include <Eigen/Core>

namespace soccerbiped {

struct StrikePoint {
  /// Offset of the contact from the ball's centre along the left normal of
  /// the foot's direction [m] (+ = strike the ball's left side).
  double offset = 0.0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< the point on the ball's equator [m], W
};

/// The strike point that turns a ball at `p_WBall`, struck by a foot moving
/// along `foot_direction` [rad], toward `target_W`. `offset_per_rad` [m/rad]
/// and `max_offset` [m] come from KickDef.
StrikePoint choose_strike_point(const Eigen::Vector2d& p_WBall, double ball_radius, double foot_direction,
                                const Eigen::Vector2d& target_W, double offset_per_rad, double max_offset);

}  // namespace soccerbiped
