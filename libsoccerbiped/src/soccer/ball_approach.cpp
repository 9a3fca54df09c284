#include "soccerbiped/soccer/ball_approach.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/soccer/ball_prediction.hpp"
#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {
namespace {

constexpr double kRollingSpeed = 0.05;  // a ball slower than this is where it is [m/s]
// Full speed while facing roughly where we go, down to turn_speed while facing far away.
double speed_for_turn(const ApproachDef& d, double turn, double speed) {
  if (turn <= d.turn_slow.x()) return speed;
  if (turn >= d.turn_slow.y()) return std::min(speed, d.turn_speed);
  const double u = (turn - d.turn_slow.x()) / (d.turn_slow.y() - d.turn_slow.x());
  return std::min(speed, speed + u * (d.turn_speed - speed));
}
// The walker as the approach sees it.
struct Walker {
  Eigen::Vector2d p_W, v_W;  // COM [m], [m/s]
  double heading;            // pelvis [rad]
};

// Close to the ball, behind it and off the lane: stop and side-step square to the line.
void stop_and_side_step(const ApproachDef& d, const Walker& w, double line_heading, const Eigen::Vector2d& n,
                        ApproachOutput* out) {
  out->heading = line_heading;
  out->heading_error = wrap_angle(w.heading - line_heading);
  out->speed = 0.0;
  out->lateral_speed = std::clamp(-d.lateral_gain * out->cross - d.lateral_damping * w.v_W.dot(n),
                                  -d.stop_lateral_speed, d.stop_lateral_speed);
}

// Behind the ball: onto the line (a vector field), and along it side-stepping.
void follow_line(const ApproachDef& d, const Walker& w, double line_heading, const Eigen::Vector2d& n,
                 double tolerance, bool facing, ApproachOutput* out) {
  out->on_line = std::abs(out->cross) < tolerance && facing && std::abs(w.v_W.dot(n)) < d.max_cross_speed;
  if (out->on_line) {
    // Near the line: stay square to it and side-step, damped by the
    // cross-track velocity (the walk answers a sideways command ~1 s late).
    out->heading = line_heading - std::clamp(d.heading_gain * out->cross, -d.max_heading_offset, d.max_heading_offset);
    const double v_cross = w.v_W.dot(n);
    out->lateral_speed = std::clamp(-d.lateral_gain * out->cross - d.lateral_damping * v_cross, -d.max_lateral_speed,
                                    d.max_lateral_speed);
  } else {
    // Aim by where the cross-track error is heading (the walk turns at a
    // bounded rate: without the look-ahead it overshoots the line).
    const double predicted = out->cross + d.steer_lookahead * w.v_W.dot(n);
    out->heading = line_heading - std::clamp(d.steer_gain * predicted, -d.max_steer_offset, d.max_steer_offset);
  }
  const double turn = std::abs(wrap_angle(out->heading - w.heading));
  out->speed = speed_for_turn(d, turn, out->distance < d.near_distance ? d.near_speed : d.speed);
}

// Level with or ahead of the ball: pass it on the side we are on; else head
// for a point on the line behind it, the farther back the farther off we are.
void go_round(const ApproachDef& d, const Walker& w, const Eigen::Vector2d& p_WBall, const Eigen::Vector2d& g,
              const Eigen::Vector2d& n, double lane_offset, ApproachOutput* out) {
  const Eigen::Vector2d rel = w.p_W - out->aim_ball_W;
  const double side = rel.dot(n) >= 0.0 ? 1.0 : -1.0;
  Eigen::Vector2d waypoint;
  if (std::abs(rel.dot(n)) < d.side_clearance && out->along > -d.pass_behind)
    waypoint = out->aim_ball_W + side * d.side_clearance * n - d.pass_behind * g;
  else
    waypoint = out->aim_ball_W - (d.behind_distance + std::abs(out->cross)) * g + lane_offset * n;
  const Eigen::Vector2d to = waypoint - w.p_W;
  out->heading = to.norm() > 1e-6 ? std::atan2(to.y(), to.x()) : w.heading;
  // Going round: keep the ball out of the way of the feet. If the ball lies
  // just ahead within the walker's width, steer away from it.
  const Eigen::Vector2d fwd(std::cos(w.heading), std::sin(w.heading));
  const Eigen::Vector2d to_ball_now = p_WBall - w.p_W;
  const double ball_ahead = to_ball_now.dot(fwd);
  const double ball_left = to_ball_now.dot(Eigen::Vector2d(-fwd.y(), fwd.x()));
  if (ball_ahead > 0.0 && ball_ahead < d.avoid_ahead && std::abs(ball_left) < d.avoid_width)
    out->heading = w.heading + (ball_left >= 0.0 ? -d.avoid_turn : d.avoid_turn);
  // Slow down while facing far from where we go, so the turn happens on the spot.
  const double turn = std::abs(wrap_angle(out->heading - w.heading));
  out->speed = speed_for_turn(d, turn, d.speed);
  out->lateral_speed = 0.0;
}

}  // namespace

ApproachOutput BallApproach::update(const Eigen::Vector2d& p_WCom, const Eigen::Vector2d& v_WCom, double heading,
                                    const Eigen::Vector2d& p_WBall, const Eigen::Vector2d& v_WBall,
                                    const Eigen::Vector2d& target_W, double lane_offset, bool predict,
                                    bool short_of_target) const {
  ApproachOutput out;
  // Aim at where a rolling ball will be when we can get there.
  out.aim_ball_W = predict && v_WBall.norm() > kRollingSpeed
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
  const Walker w{p_WCom, v_WCom, heading};
  const ApproachDef& d = def_;
  if (out.distance < d.stop_distance && out.along < -d.stop_behind && std::abs(out.cross) > d.stop_cross_error &&
      std::abs(out.cross) < d.stop_max_cross) {
    stop_and_side_step(d, w, line_heading, n, &out);
    return out;
  }
  const double tolerance = d.on_line_tolerance + d.tolerance_growth * std::max(0.0, -out.along);
  // Behind the ball far enough for the cross-track error left to be closed before reaching it.
  const bool behind = out.along < -d.behind_margin - d.behind_slope * std::max(0.0, std::abs(out.cross) - d.behind_deadband);
  const bool facing = std::abs(wrap_angle(heading - line_heading)) < d.facing_tolerance;
  out.heading_error = wrap_angle(heading - line_heading);
  out.aligned = out.along < -d.aligned_behind && std::abs(out.cross) < tolerance && facing;
  if (behind) follow_line(d, w, line_heading, n, tolerance, facing, &out);
  else go_round(d, w, p_WBall, g, n, lane_offset, &out);
  return out;
}

}  // namespace soccerbiped
