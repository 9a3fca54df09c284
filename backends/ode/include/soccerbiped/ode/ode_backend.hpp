#pragma once
/// @file
/// The ODE backend (maximal coordinates, ODE's direct dWorldStep solver).
///
/// Threads: one world must be created and stepped by one thread. ODE's
/// random constraint ordering is seeded from WorldConfig::seed at creation.

#include <memory>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped::ode {

/// A new ODE world. Throws DataError for an invalid config.
std::unique_ptr<World> make_world(const WorldConfig& config);

/// Registers make_world under the name "ode".
void register_backend(BackendRegistry& registry);

}  // namespace soccerbiped::ode
