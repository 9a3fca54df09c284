#pragma once
/// @file
/// Fall detection as the design defines it: any body other than the feet and
/// toes touches the ground, or the pelvis drops below 0.55 m. A blown-up
/// state (see check_blow_up) also counts, with its own reason.

#include <optional>
#include <string>

#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

struct FallCheck {
  bool fell = false;
  bool blew_up = false;  ///< the "fall" is a blown-up state (check_blow_up), not an outcome
  std::string reason;    ///< e.g. "lUpperLeg touched the ground"; empty if not fallen
};

struct FallDetectorConfig {
  double min_pelvis_height = 0.55;  ///< [m]
};

/// No body of a walking, falling or kicking character comes near these; past
/// them the engine has blown up and its state is noise.
struct BlowUpLimits {
  double max_body_speed = 50.0;             ///< [m/s]
  double max_body_angular_speed = 1000.0;   ///< [rad/s]
};

/// Why the snapshot is no longer a simulation (a non-finite state, or a body
/// beyond the limits), naming the body; empty if it still is one.
std::optional<std::string> check_blow_up(const CharacterModel& model, const CharacterState& state,
                                         const BlowUpLimits& limits = {});

/// Checks one snapshot (allocates only when it reports a fall).
FallCheck check_fall(const CharacterModel& model, const CharacterState& state,
                     const FallDetectorConfig& config = {});

}  // namespace soccerbiped
