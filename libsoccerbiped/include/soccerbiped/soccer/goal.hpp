#pragma once
/// @file
/// A soccer goal: the mouth's geometry, its static colliders (two posts and a
/// crossbar) and the rule that decides when a ball has gone in.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/model/static_box.hpp"

namespace soccerbiped {

/// A goal as a user describes it.
struct GoalDef {
  Eigen::Vector2d center_W = Eigen::Vector2d(21.5, 0.0);  ///< centre of the mouth on the ground [m], W
  double width = 7.32;        ///< between the posts' inner faces [m]
  double height = 2.44;       ///< ground to the crossbar's underside [m]
  double post_half = 0.06;    ///< half the posts' and bar's square section [m]
  /// Direction the mouth faces (out of the goal, toward the field) [rad]
  /// about z; empty: toward the ball's release point.
  std::optional<double> facing;
};

/// A goal placed in the world.
class Goal {
 public:
  /// Places `def`; `toward_W` is the point the mouth faces when def.facing is
  /// empty (the ball's release point). Throws DataError for a goal of no width
  /// or height, non-finite values, or a facing point on the goal line's centre.
  Goal(const GoalDef& def, const Eigen::Vector2d& toward_W);

  const Eigen::Vector2d& center_W() const { return center_W_; }
  /// Unit normal of the goal plane pointing out of the goal, W.
  const Eigen::Vector2d& normal_W() const { return normal_W_; }
  /// Unit vector along the goal line, to the left as seen from the field
  /// looking into the goal (normal_W turned −90° about z).
  Eigen::Vector2d line_W() const { return {normal_W_.y(), -normal_W_.x()}; }
  double width() const { return width_; }
  double height() const { return height_; }

  /// Signed distance of a point in front of the goal plane [m] (> 0: field side).
  double distance_in_front(const Eigen::Vector2d& p_W) const { return (p_W - center_W_).dot(normal_W_); }
  /// Position along the goal line from the centre [m].
  double along_line(const Eigen::Vector2d& p_W) const { return (p_W - center_W_).dot(line_W()); }
  /// True if a point of the plane is inside the mouth (between the posts, under the bar).
  bool in_mouth(double along, double height) const { return std::abs(along) < 0.5 * width_ && height < height_; }

  /// The posts and the crossbar as static boxes.
  std::vector<StaticBox> colliders() const;

 private:
  Eigen::Vector2d center_W_, normal_W_;
  double width_, height_, post_half_;
};

/// Where and when a ball's centre crossed the goal plane from the front.
struct GoalCrossing {
  double time = 0.0;            ///< [s]
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< crossing point [m]
  double along = 0.0;           ///< from the mouth's centre along the line [m]
  bool scored = false;          ///< inside the mouth
};

/// Watches a ball's centre from step to step and reports the first crossing
/// of the goal plane from the front (in or beside the mouth).
class GoalJudge {
 public:
  explicit GoalJudge(const Goal& goal) : goal_(goal) {}
  /// Feed the ball centre after each step; returns the crossing on the step it happens.
  std::optional<GoalCrossing> update(double time, const Eigen::Vector3d& p_WBall);
  const std::optional<GoalCrossing>& first_crossing() const { return first_; }
  const std::optional<GoalCrossing>& goal() const { return goal_scored_; }

 private:
  Goal goal_;
  std::optional<Eigen::Vector3d> last_p_W_;
  std::optional<GoalCrossing> first_, goal_scored_;
};

}  // namespace soccerbiped
