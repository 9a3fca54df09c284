#include "soccerbiped/sim/termination.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace soccerbiped {
namespace {

constexpr double kMaxBallSpeed = 100.0;  // past this a ball has blown up [m/s]
constexpr double kAfterGoal = 1.0;       // a dribble ends this long after its goal [s]

// Why the ball is not in a simulation any more, if it is not.
std::optional<std::string> ball_blow_up(const BallState& ball) {
  if (!ball.p_WBl.allFinite() || !ball.v_WBl.allFinite()) return std::string("the ball has a non-finite state");
  if (ball.v_WBl.norm() > kMaxBallSpeed)
    return fmt::format("the ball moves at {:.3g} m/s (at most {} m/s)", ball.v_WBl.norm(), kMaxBallSpeed);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> Termination::blow_up(const CharacterModel& model, const CharacterState& state,
                                                const FallCheck& fall, const BallState* ball) const {
  if (fall.blew_up) return check_blow_up(model, state);  // once, on the way out: the bare reason
  if (ball) return ball_blow_up(*ball);
  return std::nullopt;
}

bool Termination::update(std::int64_t tick, double now, const FallCheck& fall,
                         const std::optional<SoccerOutcome>& soccer) {
  bool finished = fall.fell && stop_on_fall_;
  // Soccer runs end once their outcome is decided (and, after a kick, the
  // biped has had time to show it keeps walking).
  if (soccer && !end_time_) {
    if (soccer->dribble && soccer->scored) end_time_ = now + kAfterGoal;
    if (!soccer->dribble && soccer->kick_contact_time) {
      const bool decided = soccer->crossed || (soccer->ball_at_rest && !soccer->may_kick_again);
      if (decided) end_time_ = std::max(now, *soccer->kick_contact_time + linger_);
    }
  }
  if (end_time_ && now >= *end_time_) finished = true;
  if (tick >= max_ticks_) finished = true;
  return finished;
}

}  // namespace soccerbiped
