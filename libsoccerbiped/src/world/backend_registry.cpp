#include "soccerbiped/world/backend_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

void BackendRegistry::add(std::string name, Factory factory) {
  for (auto& e : entries_) {
    if (e.first == name) {
      e.second = std::move(factory);
      return;
    }
  }
  entries_.emplace_back(std::move(name), std::move(factory));
}

std::vector<std::string> BackendRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

bool BackendRegistry::contains(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.first == name) return true;
  return false;
}

std::unique_ptr<World> BackendRegistry::create(const std::string& name,
                                               const WorldConfig& config) const {
  for (const auto& e : entries_)
    if (e.first == name) return e.second(config);
  throw DataError("backend", name,
                  fmt::format("unknown backend (built: {})",
                              entries_.empty() ? std::string("none")
                                               : fmt::format("{}", fmt::join(names(), ", "))));
}

}  // namespace soccerbiped
