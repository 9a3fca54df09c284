#pragma once
// A ball dropped in a world, for the contract tests of bounces.

#include "soccerbiped/world/world.hpp"

namespace soccerbiped::testing {

/// Adds a default ball with its lowest point `drop_height` [m] above the
/// field at (x, y), steps until the top of its first bounce and returns how
/// high its lowest point got there [m].
double first_bounce_height(World& world, double drop_height, double x = 0.0, double y = 0.0);

}  // namespace soccerbiped::testing
