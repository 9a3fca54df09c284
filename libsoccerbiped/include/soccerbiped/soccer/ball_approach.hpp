#pragma once
/// @file
/// Ball approach: walk to a point behind the ball on the line ball → target,
/// then along that line with the ball in one foot's lane. Heading steers far
/// from the line; near it, side-stepping corrects the cross-track error, so
/// the walker can stay square to the line instead of weaving on its heading.
/// A rolling ball is intercepted where the rolling law says it will be.

#include <Eigen/Core>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"

namespace soccerbiped {

/// The walker relative to the ball's line, and what to command.
/// `predict`: aim at where a rolling ball will be (off while dribbling: the
/// ball we just tapped is followed where it is).
struct ApproachOutput {
  double heading = 0.0;        ///< [rad], W
  double speed = 0.0;          ///< forward [m/s]
  double lateral_speed = 0.0;  ///< sideways, character frame, + left [m/s]
  bool on_line = false;        ///< behind the ball and within tolerance of the lane (side-stepping)
  /// Behind the ball, near the lane and facing along the line: a kick or tap may start.
  bool aligned = false;
  double heading_error = 0.0;  ///< pelvis heading minus the line's [rad]
  double along = 0.0;          ///< COM along the line from the aim ball position (< 0 behind) [m]
  double cross = 0.0;          ///< COM cross-track error from the lane (+ = left of it) [m]
  double distance = 0.0;       ///< COM to the ball, horizontal [m]
  Eigen::Vector2d aim_ball_W = Eigen::Vector2d::Zero();  ///< ball position the line starts at (predicted) [m]
  Eigen::Vector2d line_W = Eigen::Vector2d::UnitX();     ///< unit direction of play
};

class BallApproach {
 public:
  BallApproach(const ApproachDef& def, const BallParams& ball) : def_(def), ball_(ball) {}

  /// `p_WCom`, `v_WCom` COM position and velocity, `heading` the pelvis heading [rad]; `p_WBall`, `v_WBall` the
  /// ball's centre and velocity (horizontal parts used); `target_W` where the
  /// ball should go. `lane_offset` overrides def.lane_offset (the kick picks a lane).
  /// `short_of_target`: a ball predicted to roll past the target (into the
  /// goal) is aimed at where it is, so the line does not point back at the
  /// walker; off, the prediction is used as it is (a kick's follow-through).
  ApproachOutput update(const Eigen::Vector2d& p_WCom, const Eigen::Vector2d& v_WCom, double heading,
                        const Eigen::Vector2d& p_WBall,
                        const Eigen::Vector2d& v_WBall, const Eigen::Vector2d& target_W, double lane_offset,
                        bool predict = true, bool short_of_target = true) const;

  const ApproachDef& def() const { return def_; }

 private:
  ApproachDef def_;
  BallParams ball_;
};

}  // namespace soccerbiped
