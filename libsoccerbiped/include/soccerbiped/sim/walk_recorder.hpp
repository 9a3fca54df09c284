#pragma once
/// @file
/// What the runner records of the walk itself: a 10 Hz sample of the COM and
/// heading, every footstep with its request, and the tracking error.

#include <cstdint>
#include <vector>

#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped {

class WalkRecorder {
 public:
  /// Samples every `sample_every` ticks (and after the first); tracking error from `tracking_start` [s].
  WalkRecorder(std::int64_t sample_every, double tracking_start)
      : sample_every_(sample_every), tracking_start_(tracking_start) {}

  /// After tick `tick` (1 for the first) that began at `t` and ended at `now` [s].
  void record(std::int64_t tick, double t, double now, const CharacterState& state, double pelvis_heading,
              const GaitStatus& gait, double tracking_error_sq, const BallState* ball);
  /// Forget the sample taken at `now` (a blown-up state is noise).
  void drop_sample_at(double now);

  const std::vector<WalkSample>& samples() const { return samples_; }
  const std::vector<Footstep>& footsteps() const { return footsteps_; }
  /// RMS of the tracking error since tracking_start [rad].
  double tracking_error_rms() const;

 private:
  std::int64_t sample_every_;
  double tracking_start_;
  int steps_seen_ = 0;
  double tracking_sum_ = 0.0;
  std::int64_t tracking_n_ = 0;
  std::vector<WalkSample> samples_;
  std::vector<Footstep> footsteps_;
};

}  // namespace soccerbiped
