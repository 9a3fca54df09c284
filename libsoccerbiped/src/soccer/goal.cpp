#include "soccerbiped/soccer/goal.hpp"

#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

Goal::Goal(const GoalDef& def, const Eigen::Vector2d& toward_W)
    : center_W_(def.center_W), width_(def.width), height_(def.height), post_half_(def.post_half) {
  if (!def.center_W.allFinite()) throw DataError("goal", "center", "must be finite");
  if (!(def.width > 0) || !std::isfinite(def.width))
    throw DataError("goal", "width", fmt::format("must be > 0, got {}", def.width));
  if (!(def.height > 0) || !std::isfinite(def.height))
    throw DataError("goal", "height", fmt::format("must be > 0, got {}", def.height));
  if (!(def.post_half > 0) || !std::isfinite(def.post_half))
    throw DataError("goal", "post_half", fmt::format("must be > 0, got {}", def.post_half));
  if (def.facing) {
    if (!std::isfinite(*def.facing)) throw DataError("goal", "facing", "must be finite");
    normal_W_ = Eigen::Vector2d(std::cos(*def.facing), std::sin(*def.facing));
  } else {
    const Eigen::Vector2d d = toward_W - def.center_W;
    if (!d.allFinite() || d.norm() < 1e-6)
      throw DataError("goal", "center", "the goal cannot face a point at its own centre");
    normal_W_ = d.normalized();
  }
}

std::vector<StaticBox> Goal::colliders() const {
  const Eigen::Vector2d line = line_W();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(std::atan2(normal_W_.y(), normal_W_.x()), Eigen::Vector3d::UnitZ()));
  std::vector<StaticBox> boxes;
  for (double side : {-1.0, 1.0}) {
    StaticBox post;
    const Eigen::Vector2d c = center_W_ + side * (0.5 * width_ + post_half_) * line;
    post.center_W = Eigen::Vector3d(c.x(), c.y(), 0.5 * (height_ + 2 * post_half_));
    post.half_extents = Eigen::Vector3d(post_half_, post_half_, 0.5 * (height_ + 2 * post_half_));
    post.q_W = q;
    boxes.push_back(post);
  }
  StaticBox bar;
  bar.center_W = Eigen::Vector3d(center_W_.x(), center_W_.y(), height_ + post_half_);
  bar.half_extents = Eigen::Vector3d(post_half_, 0.5 * width_, post_half_);
  bar.q_W = q;
  boxes.push_back(bar);
  return boxes;
}

std::optional<GoalCrossing> GoalJudge::update(double time, const Eigen::Vector3d& p_WBall) {
  std::optional<GoalCrossing> out;
  if (last_p_W_) {
    const double d0 = goal_.distance_in_front(last_p_W_->head<2>());
    const double d1 = goal_.distance_in_front(p_WBall.head<2>());
    if (d0 > 0.0 && d1 <= 0.0) {
      const double s = d0 / (d0 - d1);  // where on the step's segment the plane lies
      GoalCrossing c;
      c.time = time;
      c.p_W = *last_p_W_ + s * (p_WBall - *last_p_W_);
      c.along = goal_.along_line(c.p_W.head<2>());
      c.scored = goal_.in_mouth(c.along, c.p_W.z());
      if (!first_) first_ = c;
      if (c.scored && !goal_scored_) goal_scored_ = c;
      out = c;
    }
  }
  last_p_W_ = p_WBall;
  return out;
}

}  // namespace soccerbiped
