#include "soccerbiped/fall_detector.hpp"

#include <fmt/format.h>

namespace soccerbiped {

FallCheck check_fall(const CharacterModel& model, const CharacterState& state,
                     const FallDetectorConfig& config) {
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    const BodyState& b = state.bodies[i];
    if (!b.p_WB.allFinite() || !b.v_WB.allFinite() || !b.w_WB.allFinite() || !b.q_WB.coeffs().allFinite())
      return {true, fmt::format("the simulation blew up: {} has a non-finite state", model.bodies[i].name)};
  }
  for (std::size_t i = 0; i < state.bodies.size(); ++i)
    if (model.bodies[i].foot == FootSide::kNone && state.bodies[i].contact.touches_ground)
      return {true, fmt::format("{} touched the ground", model.bodies[i].name)};
  const double z = state.bodies[model.root].p_WB.z();
  if (z < config.min_pelvis_height)
    return {true, fmt::format("pelvis dropped to {:.3f} m (below {} m)", z, config.min_pelvis_height)};
  return {};
}

}  // namespace soccerbiped
