#pragma once
/// @file
/// The Bullet backend: each character is one btMultiBody (Featherstone,
/// reduced coordinates; a universal joint is two revolutes through a massless
/// link), balls are rigid bodies, Bullet in double precision. Exactly one
/// fixed step per World::step. Friction is a box (per direction), as in ODE.
///
/// Known gap: ball-joint limits are not enforced (Bullet 3.24 offers only
/// symmetric spherical limits); hinge and universal limits are.

#include <memory>

#include "soccerbiped/backend_registry.hpp"
#include "soccerbiped/world.hpp"

namespace soccerbiped::bullet {

/// A new Bullet world. Throws DataError for an invalid config.
std::unique_ptr<World> make_world(const WorldConfig& config);

/// Registers make_world under the name "bullet".
void register_backend(BackendRegistry& registry);

}  // namespace soccerbiped::bullet
