#pragma once
// The backends this build has, for tests that run on every one of them.

#include <string>
#include <vector>

#include "soccerbiped/world/backend_registry.hpp"

namespace soccerbiped::testing {

/// A registry with every backend the build enabled.
const BackendRegistry& backends();
/// Their names, for Catch2's GENERATE(from_range(...)).
std::vector<std::string> backend_names();
/// Whether the soccer skills' finer figures are asserted on `backend`: ODE and
/// Bullet, which the skills were tuned and measured on. On another engine
/// (MuJoCo) the default kick and dribble must score; its families are
/// reported in examples/eval/RESULTS.md.
bool soccer_tuned(const std::string& backend);

}  // namespace soccerbiped::testing
