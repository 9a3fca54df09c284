#include "soccerbiped/sim/ball_recorder.hpp"

#include <algorithm>

#include "soccerbiped/soccer/ball_contact.hpp"

namespace soccerbiped {

void BallRecorder::record(double now, const BallState& ball, const Eigen::Vector3d& p_WCom, bool before_goal) {
  BallReport& r = report_;
  r.max_speed = std::max(r.max_speed, ball.v_WBl.norm());
  const bool touching = ball.from_character_W.squaredNorm() > 0.0;
  if (touching && !touching_ && now - last_touch_time_ > kBallContactGap) {
    ++r.touches;
    if (!r.first_touch_time) r.first_touch_time = now;
  }
  if (touching) last_touch_time_ = now;
  touching_ = touching;
  if (r.first_touch_time && before_goal)
    r.max_distance_from_com = std::max(r.max_distance_from_com, (ball.p_WBl.head<2>() - p_WCom.head<2>()).norm());
}

bool GoalRecorder::record(double now, const BallState& ball) {
  const std::optional<GoalCrossing> c = judge_.update(now, ball.p_WBl);
  if (!c) return false;
  if (!report_.crossing) {
    report_.crossing = c->p_W;
    report_.lateral_miss = c->along;
  }
  if (!c->scored || report_.scored) return false;
  report_.scored = true;
  report_.time = now;
  report_.crossing = c->p_W;
  report_.lateral_miss = c->along;
  return true;
}

}  // namespace soccerbiped
