#pragma once
/// @file
/// When a run ends, and how: a fall (with stop_on_fall), a blown-up engine
/// state, a soccer outcome decided (a goal; a kicked ball in or at rest) plus
/// its linger time, or the scenario's duration.

#include <cstdint>
#include <optional>
#include <string>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/sim/fall_detector.hpp"

namespace soccerbiped {

/// The soccer outcome as far as ending the run goes.
struct SoccerOutcome {
  bool dribble = false;              ///< the task is a dribble (else a kick)
  bool scored = false;
  bool crossed = false;              ///< the ball crossed the goal plane
  std::optional<double> kick_contact_time;  ///< [s]
  bool ball_at_rest = false;         ///< after the kick
  bool may_kick_again = false;
};

class Termination {
 public:
  Termination(std::int64_t max_ticks, bool stop_on_fall, double linger)
      : max_ticks_(max_ticks), stop_on_fall_(stop_on_fall), linger_(linger) {}

  /// Why the state is no longer a simulation (the character's bodies, or the
  /// ball's), if it is not.
  std::optional<std::string> blow_up(const CharacterModel& model, const CharacterState& state,
                                     const FallCheck& fall, const BallState* ball) const;
  /// True when the run is over after tick `tick` ending at `now` [s].
  bool update(std::int64_t tick, double now, const FallCheck& fall, const std::optional<SoccerOutcome>& soccer);
  /// The end time a soccer outcome set, if one did.
  const std::optional<double>& end_time() const { return end_time_; }

 private:
  std::int64_t max_ticks_;
  bool stop_on_fall_;
  double linger_;
  std::optional<double> end_time_;
};

}  // namespace soccerbiped
