#pragma once
/// @file
/// The backend contract kit: the checks every World implementation must pass
/// (world/world.hpp's rules — steps, contact forces, touches, pair rules,
/// rolling resistance, joint axes and limits, torques, bodies added mid-run,
/// the penalty ground switch), run against the backends a program registers.
///
///   int main(int argc, char** argv) {
///     soccerbiped::BackendRegistry registry;
///     my_engine::register_backend(registry);   // and any others to compare with
///     return soccerbiped::contract::run(registry, argc, argv);
///   }
///
/// Each check runs on every registered backend; checks that compare engines
/// with each other pass trivially when one backend is registered alone, so
/// register a built-in one (e.g. SoccerBiped::ode) beside yours.

#include "soccerbiped/world/backend_registry.hpp"

namespace soccerbiped::contract {

/// Runs the whole suite on every backend in `registry` (which must outlive
/// the call). argc/argv take Catch2's command line (e.g. a test name, -s, -r
/// junit). Returns the number of failed checks, capped at 255 (0: all pass).
int run(const BackendRegistry& registry, int argc, char** argv);

}  // namespace soccerbiped::contract
