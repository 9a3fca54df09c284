#pragma once
/// @file
/// The one exception type for bad input data (character and controller files,
/// command-line values turned into configs).

#include <stdexcept>
#include <string>

namespace soccerbiped {

/// Thrown when a data file or a configuration value is invalid.
///
/// what() reads "<source>: <path>: <reason>", for example
/// "biped90.json: /joints/3/limits: lower 0.4 > upper 0.2". `path` is a JSON
/// pointer (RFC 6901) into the document, or a field name for configs built in
/// code; it is empty when the document as a whole is at fault (e.g. malformed
/// JSON), and what() then reads "<source>: <reason>".
class DataError : public std::runtime_error {
 public:
  DataError(std::string source, std::string path, std::string reason);

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  std::string path_;
  std::string reason_;
};

}  // namespace soccerbiped
