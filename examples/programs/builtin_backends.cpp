// The installation's own backends, for programs that extend the registry.
#include "soccerbiped/programs/programs.hpp"
#include "soccerbiped_builtin_backends.hpp"

namespace soccerbiped::programs {

void register_builtin_backends(BackendRegistry& backends) {
  for (const std::string& name : builtin_backends().names())
    backends.add(name, [name](const WorldConfig& config) { return builtin_backends().create(name, config); });
}

}  // namespace soccerbiped::programs
