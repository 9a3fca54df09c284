#include "soccerbiped/soccer/ball_approach.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/soccer/ball_prediction.hpp"
#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {
namespace {
// Full speed while facing roughly where we go, down to turn_speed while facing far away.
double speed_for_turn(const ApproachDef& d, double turn, double speed) {
  if (turn <= d.turn_slow.x()) return speed;
  if (turn >= d.turn_slow.y()) return std::min(speed, d.turn_speed);
  const double u = (turn - d.turn_slow.x()) / (d.turn_slow.y() - d.turn_slow.x());
  return std::min(speed, speed + u * (d.turn_speed - speed));
}
}  // namespace

ApproachOutput BallApproach::update(const Eigen::Vector2d& p_WCom, const Eigen::Vector2d& v_WCom, double heading,
                                    const Eigen::Vector2d& p_WBall,
                                    const Eigen::Vector2d& v_WBall, const Eigen::Vector2d& target_W,
                                    double lane_offset, bool predict, bool short_of_target) const {
  ApproachOutput out;
  // Aim at where a rolling ball will be when we can get there.
  out.aim_ball_W = predict && v_WBall.norm() > 0.05
                       ? intercept_rolling_ball(p_WBall, v_WBall, ball_, p_WCom, def_.intercept_speed).p_W
                       : p_WBall;
  // A ball that will roll past the target (into the goal) is not met beyond
  // it: the line from there would point back at the walker.
  if (short_of_target && (target_W - out.aim_ball_W).dot(target_W - p_WBall) <= 0.0) out.aim_ball_W = p_WBall;
  Eigen::Vector2d g = target_W - out.aim_ball_W;
  if (g.norm() < 1e-6) g = Eigen::Vector2d(std::cos(heading), std::sin(heading));
  g.normalize();
  out.line_W = g;
  const Eigen::Vector2d n(-g.y(), g.x());
  const Eigen::Vector2d rel = p_WCom - out.aim_ball_W;
  out.along = rel.dot(g);
  out.cross = rel.dot(n) - lane_offset;
  out.distance = (p_WCom - p_WBall).norm();
  const double line_heading = std::atan2(g.y(), g.x());

  // Close to the ball, behind it and off the lane: stop and side-step square to the line.
  if (out.distance < def_.stop_distance && out.along < -def_.stop_behind && std::abs(out.cross) > def_.stop_cross_error &&
      std::abs(out.cross) < def_.stop_max_cross) {
    out.heading = line_heading;
    out.heading_error = wrap_angle(heading - line_heading);
    out.speed = 0.0;
    out.lateral_speed = std::clamp(-def_.lateral_gain * out.cross - def_.lateral_damping * v_WCom.dot(n),
                                   -def_.stop_lateral_speed, def_.stop_lateral_speed);
    return out;
  }
  const double tolerance = def_.on_line_tolerance + def_.tolerance_growth * std::max(0.0, -out.along);
  // Behind the ball far enough for the cross-track error left to be closed
  // before reaching it: then steer onto the line (a vector field).
  const bool behind =
      out.along < -def_.behind_margin - def_.behind_slope * std::max(0.0, std::abs(out.cross) - def_.behind_deadband);
  const bool facing = std::abs(wrap_angle(heading - line_heading)) < def_.facing_tolerance;
  out.heading_error = wrap_angle(heading - line_heading);
  out.aligned = out.along < -def_.aligned_behind && std::abs(out.cross) < tolerance && facing;
  if (behind) {
    out.on_line = std::abs(out.cross) < tolerance && facing && std::abs(v_WCom.dot(n)) < def_.max_cross_speed;
    if (out.on_line) {
      // Near the line: stay square to it and side-step, damped by the
      // cross-track velocity (the walk answers a sideways command ~1 s late).
      out.heading = line_heading - std::clamp(def_.heading_gain * out.cross, -def_.max_heading_offset,
                                              def_.max_heading_offset);
      const double v_cross = v_WCom.dot(n);
      out.lateral_speed = std::clamp(-def_.lateral_gain * out.cross - def_.lateral_damping * v_cross,
                                     -def_.max_lateral_speed, def_.max_lateral_speed);
    } else {
      // Aim by where the cross-track error is heading (the walk turns at a
      // bounded rate: without the look-ahead it overshoots the line).
      const double predicted = out.cross + def_.steer_lookahead * v_WCom.dot(n);
      out.heading = line_heading - std::clamp(def_.steer_gain * predicted, -def_.max_steer_offset, def_.max_steer_offset);
    }
    const double turn = std::abs(wrap_angle(out.heading - heading));
    out.speed = speed_for_turn(def_, turn, out.distance < def_.near_distance ? def_.near_speed : def_.speed);
    return out;
  }
  // Level with or ahead of the ball: pass it on the side we are on; else head
  // for a point on the line behind it, the farther back the farther off we are.
  const double side = rel.dot(n) >= 0.0 ? 1.0 : -1.0;
  Eigen::Vector2d waypoint;
  if (std::abs(rel.dot(n)) < def_.side_clearance && out.along > -def_.pass_behind)
    waypoint = out.aim_ball_W + side * def_.side_clearance * n - def_.pass_behind * g;
  else
    waypoint = out.aim_ball_W - (def_.behind_distance + std::abs(out.cross)) * g + lane_offset * n;
  const Eigen::Vector2d to = waypoint - p_WCom;
  out.heading = to.norm() > 1e-6 ? std::atan2(to.y(), to.x()) : heading;
  // Going round: keep the ball out of the way of the feet. If the ball lies
  // just ahead within the walker's width, steer away from it.
  const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d to_ball_now = p_WBall - p_WCom;
  const double ball_ahead = to_ball_now.dot(fwd);
  const double ball_left = to_ball_now.dot(Eigen::Vector2d(-fwd.y(), fwd.x()));
  if (ball_ahead > 0.0 && ball_ahead < def_.avoid_ahead && std::abs(ball_left) < def_.avoid_width)
    out.heading = heading + (ball_left >= 0.0 ? -def_.avoid_turn : def_.avoid_turn);
  // Slow down while facing far from where we go, so the turn happens on the spot.
  const double turn = std::abs(wrap_angle(out.heading - heading));
  out.speed = speed_for_turn(def_, turn, def_.speed);
  out.lateral_speed = 0.0;
  return out;
}

}  // namespace soccerbiped
