#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {
namespace {

std::string compose(const std::string& source, const std::string& path, const std::string& reason) {
  std::string out = source;
  if (!path.empty()) out += ": " + path;
  out += ": " + reason;
  return out;
}

}  // namespace

DataError::DataError(std::string source, std::string path, std::string reason)
    : std::runtime_error(compose(source, path, reason)),
      source_(std::move(source)),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

}  // namespace soccerbiped
