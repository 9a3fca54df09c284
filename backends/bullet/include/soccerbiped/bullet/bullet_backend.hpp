#pragma once
/// @file
/// The Bullet backend: each character is one btMultiBody (Featherstone,
/// reduced coordinates; a universal joint is two revolutes through a massless
/// link), balls are rigid bodies, Bullet in double precision. Exactly one
/// fixed step per World::step. Friction is a box (per direction), as in ODE.
///
/// Joint limits: hinges and universals exactly. Ball joints only approximately
/// (exact_ball_joint_limits() is false): Bullet 3.24's spherical limit is
/// symmetric and uses its own angle decomposition, so each swing axis gets the
/// tighter of the model's two bounds and the twist the mean half-range; under a
/// sustained large torque a joint can pass the model's bound by ~0.2–0.8 rad.
/// Without these limits the walk's push robustness drops to half (measured).

#include <memory>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped::bullet {

/// A new Bullet world. Throws DataError for an invalid config.
std::unique_ptr<World> make_world(const WorldConfig& config);

/// Registers make_world under the name "bullet".
void register_backend(BackendRegistry& registry);

}  // namespace soccerbiped::bullet
