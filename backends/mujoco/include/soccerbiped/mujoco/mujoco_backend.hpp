#pragma once
/// @file
/// The MuJoCo backend (MuJoCo 2.2, generalised coordinates, soft contacts,
/// Newton solver, elliptic friction cones).
///
/// Each character is one free-joint tree: a ball joint is three hinges about
/// its axes a0, a1, a2 at one point, so its Euler-angle limits are exact; a
/// universal joint is two hinges. MuJoCo compiles its model, so the world
/// keeps an engine-neutral description and recompiles it when an object is
/// added or a body's ground contact is switched, carrying the state over; the
/// first compile happens on first use.
///
/// Materials: MuJoCo's contact is a damped spring, so a restitution becomes
/// its damping ratio, with a stiffness the step can carry (a ball lying on the
/// field softer, impacts stiffer); a ball touching the field slower than the
/// bounce velocity is critically damped; contacts without restitution take
/// the material's time constant c/k. Friction is an elliptic cone. Details
/// and measurements: libsoccerbiped/docs/backends.md and mujoco_world.cpp.
///
/// Threads: one world must be created and stepped by one thread.

#include <memory>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped::mujoco {

/// A new MuJoCo world. Throws DataError for an invalid config.
std::unique_ptr<World> make_world(const WorldConfig& config);

/// Registers make_world under the name "mujoco".
void register_backend(BackendRegistry& registry);

}  // namespace soccerbiped::mujoco
