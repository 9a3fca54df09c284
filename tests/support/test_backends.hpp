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

}  // namespace soccerbiped::testing
