#pragma once
/// @file
/// Fall detection as the design defines it: any body other than the feet and
/// toes touches the ground, or the pelvis drops below 0.55 m. A state that is
/// no longer finite (a blown-up simulation) also counts, with its own reason.

#include <string>

#include "soccerbiped/character_model.hpp"
#include "soccerbiped/character_state.hpp"

namespace soccerbiped {

struct FallCheck {
  bool fell = false;
  std::string reason;  ///< e.g. "lUpperLeg touched the ground"; empty if not fallen
};

struct FallDetectorConfig {
  double min_pelvis_height = 0.55;  ///< [m]
};

/// Checks one snapshot (allocates only when it reports a fall).
FallCheck check_fall(const CharacterModel& model, const CharacterState& state,
                     const FallDetectorConfig& config = {});

}  // namespace soccerbiped
