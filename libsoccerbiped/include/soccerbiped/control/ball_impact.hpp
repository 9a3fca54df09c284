#pragma once
/// @file
/// A foot–ball impact as the walk's learning sees it: how long ago the
/// character's contact with the ball began, and the impulse it has taken
/// since (∫ contact force dt [N·s] = ball mass × the ball's change of velocity).

#include <Eigen/Core>

namespace soccerbiped {

class BallImpactTracker {
 public:
  /// `window`: how long after the contact begins it counts as an impact [s];
  /// `min_impulse`: below this [N·s] it does not (a graze, or its first instant).
  explicit BallImpactTracker(double window = 0.3, double min_impulse = 0.1)
      : window_(window), min_impulse_(min_impulse) {}

  /// Feeds the last step (`dt` [s]): whether any body touched the ball, and
  /// the sum of the ball's contact forces on the character [N], W. A contact
  /// that begins after a step without one restarts the clock and the impulse.
  void update(bool touching, const Eigen::Vector3d& f_ball_W, double dt);

  /// Within the window, with at least the minimum impulse.
  bool active() const { return age_ >= 0.0 && age_ < window_ && impulse() >= min_impulse_; }
  /// Time since the contact began, over the window: in [0, 1) while active.
  double phase() const { return age_ < 0.0 ? 0.0 : age_ / window_; }
  /// Magnitude of the impulse since the contact began [N·s] (within the window).
  double impulse() const { return impulse_W_.norm(); }
  /// Time since the last contact began [s]; < 0 before any.
  double age() const { return age_; }
  double window() const { return window_; }

 private:
  double window_, min_impulse_;
  bool touching_ = false;
  double age_ = -1.0;
  Eigen::Vector3d impulse_W_ = Eigen::Vector3d::Zero();
};

}  // namespace soccerbiped
