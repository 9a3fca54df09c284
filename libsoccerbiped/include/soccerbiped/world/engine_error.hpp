#pragma once
/// @file
/// What a backend throws when its engine reports that it cannot go on.

#include <stdexcept>
#include <string>

namespace soccerbiped {

/// Thrown by a backend (from World::step, typically) when the engine stops on
/// an internal error instead of returning — ODE's "assertion failed" on a
/// state that has left the numbers, say. The world is unusable afterwards;
/// ScenarioRun ends the run as a blown-up simulation.
class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace soccerbiped
