#include "soccerbiped/control/ball_impact.hpp"

namespace soccerbiped {

void BallImpactTracker::update(bool touching, const Eigen::Vector3d& f_ball_W, double dt) {
  if (touching && !touching_) {
    age_ = 0.0;
    impulse_W_.setZero();
  } else if (age_ >= 0.0) {
    age_ += dt;
  }
  touching_ = touching;
  // The force acted during the step just taken; after the window the impulse
  // of that impact is final.
  if (age_ >= 0.0 && age_ < window_) impulse_W_ += f_ball_W * dt;
}

}  // namespace soccerbiped
