#pragma once
/// @file
/// Create worlds by backend name. Backends register themselves explicitly
/// (e.g. soccerbiped::ode::register_backend(registry)), so nothing depends on
/// static initialisers and a program lists exactly what it linked.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "soccerbiped/world/world.hpp"

namespace soccerbiped {

class BackendRegistry {
 public:
  using Factory = std::function<std::unique_ptr<World>(const WorldConfig&)>;

  /// Registers (or replaces) a backend under `name`.
  void add(std::string name, Factory factory);
  /// Names in registration order.
  std::vector<std::string> names() const;
  bool contains(const std::string& name) const;
  /// Throws DataError (source "backend") for an unknown name, listing the known ones.
  std::unique_ptr<World> create(const std::string& name, const WorldConfig& config = {}) const;

 private:
  std::vector<std::pair<std::string, Factory>> entries_;
};

}  // namespace soccerbiped
