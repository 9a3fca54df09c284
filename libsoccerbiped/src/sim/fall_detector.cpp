#include "soccerbiped/sim/fall_detector.hpp"

#include <fmt/format.h>

namespace soccerbiped {

std::optional<std::string> check_blow_up(const CharacterModel& model, const CharacterState& state,
                                         const BlowUpLimits& limits) {
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    const BodyState& b = state.bodies[i];
    const std::string& name = model.bodies[i].name;
    if (!b.p_WB.allFinite() || !b.v_WB.allFinite() || !b.w_WB.allFinite() || !b.q_WB.coeffs().allFinite())
      return fmt::format("{} has a non-finite state", name);
    if (b.v_WB.norm() > limits.max_body_speed)
      return fmt::format("{} moves at {:.3g} m/s (a character body stays below {} m/s)", name, b.v_WB.norm(),
                         limits.max_body_speed);
    if (b.w_WB.norm() > limits.max_body_angular_speed)
      return fmt::format("{} spins at {:.3g} rad/s (a character body stays below {} rad/s)", name, b.w_WB.norm(),
                         limits.max_body_angular_speed);
  }
  return std::nullopt;
}

FallCheck check_fall(const CharacterModel& model, const CharacterState& state,
                     const FallDetectorConfig& config) {
  if (const auto why = check_blow_up(model, state)) return {true, true, "the simulation blew up: " + *why};
  for (std::size_t i = 0; i < state.bodies.size(); ++i)
    if (model.bodies[i].foot == FootSide::kNone && state.bodies[i].contact.touches_ground)
      return {true, false, fmt::format("{} touched the ground", model.bodies[i].name)};
  const double z = state.bodies[model.root].p_WB.z();
  if (z < config.min_pelvis_height)
    return {true, false, fmt::format("pelvis dropped to {:.3f} m (below {} m)", z, config.min_pelvis_height)};
  return {};
}

}  // namespace soccerbiped
