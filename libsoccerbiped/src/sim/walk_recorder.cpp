#include "soccerbiped/sim/walk_recorder.hpp"

#include <cmath>

namespace soccerbiped {

void WalkRecorder::record(std::int64_t tick, double t, double now, const CharacterState& state, double pelvis_heading,
                          const GaitStatus& gait, double tracking_error_sq, const BallState* ball) {
  if (t >= tracking_start_) {
    tracking_sum_ += tracking_error_sq;
    ++tracking_n_;
  }
  if (gait.steps_taken != steps_seen_) {
    steps_seen_ = gait.steps_taken;
    footsteps_.push_back({now, index_of(gait.stance), gait.last_footstep_W, gait.last_footstep_target_W});
  }
  if (tick % sample_every_ == 0 || tick == 1) {
    WalkSample s{now, state.p_WCom, state.v_WCom, pelvis_heading, std::nullopt};
    if (ball) s.p_WBall = ball->p_WBl;
    samples_.push_back(s);
  }
}

void WalkRecorder::drop_sample_at(double now) {
  if (!samples_.empty() && samples_.back().time == now) samples_.pop_back();
}

double WalkRecorder::tracking_error_rms() const {
  return tracking_n_ > 0 ? std::sqrt(tracking_sum_ / tracking_n_) : 0.0;
}

}  // namespace soccerbiped
