#pragma once
/// @file
/// The example programs as functions over a backend registry, so that a
/// user's own `main` with one more backend gets the same command lines:
///
///   int main(int argc, char** argv) {
///     soccerbiped::BackendRegistry backends;
///     soccerbiped::programs::register_builtin_backends(backends);
///     backends.add("mine", &my::make_world);             // --backend mine
///     return soccerbiped::programs::walk(backends, argc, argv);
///   }
///
/// Each returns the program's exit status (0 success, 1 the task failed, 2 bad
/// input, 3 internal error) and prints what the installed program prints.

#include "soccerbiped/world/backend_registry.hpp"

namespace soccerbiped::programs {

/// Adds every backend this installation was built with (ode, bullet, mujoco).
void register_builtin_backends(BackendRegistry& backends);

int walk(const BackendRegistry& backends, int argc, char** argv);     ///< soccerbiped-walk
int kick(const BackendRegistry& backends, int argc, char** argv);     ///< soccerbiped-kick
int dribble(const BackendRegistry& backends, int argc, char** argv);  ///< soccerbiped-dribble
int eval(const BackendRegistry& backends, int argc, char** argv);     ///< soccerbiped-eval

}  // namespace soccerbiped::programs
