#pragma once
// The registry the contract checks run on (set by contract::run).

#include <string>
#include <vector>

#include "soccerbiped/world/backend_registry.hpp"

namespace soccerbiped::contract {

/// The registry given to run().
const BackendRegistry& backends();
/// Its names, for Catch2's GENERATE(from_range(...)).
std::vector<std::string> backend_names();

namespace detail {
void set_backends(const BackendRegistry* registry);
}

}  // namespace soccerbiped::contract
