#include "soccerbiped/sim/kick_recorder.hpp"

#include <cmath>

namespace soccerbiped {
namespace {

constexpr double kLaunchWindow = 0.1;  // the launch is the top ball speed this soon after contact [s]
constexpr double kRestSpeed = 0.05;    // a ball slower than this is at rest [m/s]

}  // namespace

void KickRecorder::record(double now, const BallState& ball, const SoccerTask& task) {
  if (task.kicks().empty()) return;
  if (task.skill() == SoccerSkill::kDribble) record_taps(now, ball, task);
  if (task.skill() == SoccerSkill::kKick) record_kick(now, ball, task);
}

void KickRecorder::record_taps(double now, const BallState& ball, const SoccerTask& task) {
  const KickRecord& k = task.kicks().back();
  if (task.kicks().size() > taps_recorded_ && k.contact_time) {
    taps_recorded_ = task.kicks().size();
    KickRecord tap = k;
    tap.ball_speed = 0.0;
    tap.launch_direction = 0.0;
    taps_.push_back(tap);
  }
  if (taps_.empty()) return;
  KickRecord& last = taps_.back();
  const double speed = ball.v_WBl.norm();
  if (now <= *last.contact_time + kLaunchWindow && speed > last.ball_speed) {
    last.ball_speed = speed;
    last.launch_direction = std::atan2(ball.v_WBl.y(), ball.v_WBl.x());
  }
}

void KickRecorder::record_kick(double now, const BallState& ball, const SoccerTask& task) {
  const KickRecord& k = task.kicks().back();
  // A kick is recorded once the ball has left the foot.
  if (task.kicked() && task.kicks().size() > kicks_recorded_ && k.contact_time) {
    kicks_recorded_ = task.kicks().size();
    ball_rest_time_.reset();
    kick_contact_time_ = *k.contact_time;
    kick_ = k;
    kick_->ball_speed = 0.0;
    kick_->launch_direction = 0.0;
    kick_->commanded_distance = commanded_distance_;
    kick_->attempt = static_cast<int>(kicks_recorded_);
  }
  if (!kick_contact_time_ || !kick_) return;
  const double speed = ball.v_WBl.norm();
  if (now <= *kick_contact_time_ + kLaunchWindow) {
    if (speed > kick_->ball_speed) {
      kick_->ball_speed = speed;
      kick_->launch_direction = std::atan2(ball.v_WBl.y(), ball.v_WBl.x());
    }
  } else if (!ball_rest_time_ && speed < kRestSpeed) {
    ball_rest_time_ = now;
    // From where the skill's latest kick met the ball.
    if (k.contact_p_W) kick_->rest_distance = (ball.p_WBl - *k.contact_p_W).head<2>().norm();
  }
}

}  // namespace soccerbiped
