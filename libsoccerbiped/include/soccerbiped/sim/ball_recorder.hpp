#pragma once
/// @file
/// What the runner records of the ball: touches (contacts 0.05 s apart), its
/// top speed, how far it gets from the COM after the first touch, and the goal
/// (the first crossing of the goal plane, and a score).

#include <optional>

#include <Eigen/Core>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/sim/report.hpp"
#include "soccerbiped/soccer/goal.hpp"

namespace soccerbiped {

class BallRecorder {
 public:
  explicit BallRecorder(const Eigen::Vector3d& p_WStart) { report_.start = p_WStart; }

  /// After a tick ending at `now` [s]; `before_goal`: no goal scored yet.
  void record(double now, const BallState& ball, const Eigen::Vector3d& p_WCom, bool before_goal);
  const BallReport& report() const { return report_; }

 private:
  BallReport report_;
  double last_touch_time_ = -1.0;
  bool touching_ = false;
};

class GoalRecorder {
 public:
  explicit GoalRecorder(const Goal& goal) : judge_(goal) {}

  /// After a tick; true on the tick the ball goes in.
  bool record(double now, const BallState& ball);
  const GoalReport& report() const { return report_; }

 private:
  GoalJudge judge_;
  GoalReport report_;
};

}  // namespace soccerbiped
