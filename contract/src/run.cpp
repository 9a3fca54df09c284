// The kit's entry point: a Catch2 session over the checks in checks/.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <algorithm>

#include "contract_backends.hpp"
#include "soccerbiped/contract/contract.hpp"

// Catch2 registers the checks from static initialisers, which a static link
// drops unless something refers to their object files: each defines an anchor.
#define SOCCERBIPED_CONTRACT_ANCHORS(X) X(ball) X(character) X(penalty) X(torque) X(world_rules)
#define SOCCERBIPED_DECLARE_ANCHOR(name) namespace soccerbiped::contract::anchors { int name(); }
SOCCERBIPED_CONTRACT_ANCHORS(SOCCERBIPED_DECLARE_ANCHOR)
#undef SOCCERBIPED_DECLARE_ANCHOR

namespace soccerbiped::contract {
namespace {
const BackendRegistry* g_registry = nullptr;
}

const BackendRegistry& backends() { return *g_registry; }
std::vector<std::string> backend_names() { return g_registry->names(); }
void detail::set_backends(const BackendRegistry* registry) { g_registry = registry; }

int run(const BackendRegistry& registry, int argc, char** argv) {
  int linked = 0;
#define SOCCERBIPED_CALL_ANCHOR(name) linked += anchors::name();
  SOCCERBIPED_CONTRACT_ANCHORS(SOCCERBIPED_CALL_ANCHOR)
#undef SOCCERBIPED_CALL_ANCHOR
  (void)linked;
  detail::set_backends(&registry);
  const int failed = Catch::Session().run(argc, argv);
  detail::set_backends(nullptr);
  return std::min(failed, 255);
}

}  // namespace soccerbiped::contract
