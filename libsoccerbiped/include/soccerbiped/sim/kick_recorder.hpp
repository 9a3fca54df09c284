#pragma once
/// @file
/// What the runner records of kicks and dribble taps: the skill's record of
/// each, completed with the ball's launch (its top speed within 0.1 s of
/// contact, and the direction then) and, for a kick, where the ball came to rest.

#include <cstddef>
#include <optional>
#include <vector>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/soccer/kick_record.hpp"
#include "soccerbiped/soccer/soccer_task.hpp"

namespace soccerbiped {

class KickRecorder {
 public:
  /// `commanded_distance`: an open-field kick's commanded distance [m], if any.
  explicit KickRecorder(std::optional<double> commanded_distance) : commanded_distance_(commanded_distance) {}

  /// After a tick ending at `now` [s].
  void record(double now, const BallState& ball, const SoccerTask& task);

  /// The latest kick, once its ball contact has ended.
  const std::optional<KickRecord>& kick() const { return kick_; }
  const std::vector<KickRecord>& taps() const { return taps_; }
  /// When the latest kick's contact began, and when its ball came to rest [s].
  const std::optional<double>& kick_contact_time() const { return kick_contact_time_; }
  const std::optional<double>& ball_rest_time() const { return ball_rest_time_; }

 private:
  void record_taps(double now, const BallState& ball, const SoccerTask& task);
  void record_kick(double now, const BallState& ball, const SoccerTask& task);

  std::optional<double> commanded_distance_;
  std::optional<KickRecord> kick_;
  std::vector<KickRecord> taps_;
  std::size_t kicks_recorded_ = 0;
  std::size_t taps_recorded_ = 0;
  std::optional<double> kick_contact_time_;
  std::optional<double> ball_rest_time_;
};

}  // namespace soccerbiped
