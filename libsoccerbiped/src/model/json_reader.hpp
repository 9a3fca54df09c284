#pragma once
// Private: a read-only view of a JSON value that knows its JSON-pointer path,
// so every validation error can name file, path and reason.

#include <set>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "soccerbiped/model/json_text.hpp"

namespace soccerbiped::detail {

/// The object members a loader read. A member it never read is a typo or a
/// field of another format: reject_unread() names it instead of ignoring it.
class ReadLog {
 public:
  void mark(const nlohmann::json* object, const std::string& key) { read_.emplace(object, key); }
  /// Fails with DataError at the first member (depth first, in document
  /// order) of `doc` that was never read, except comments: "description"
  /// and any member whose name starts with '_'.
  void reject_unread(const nlohmann::json& doc, const std::string& source) const;

 private:
  void check(const nlohmann::json& value, const std::string& path, const std::string& source) const;
  std::set<std::pair<const nlohmann::json*, std::string>> read_;
};

class JsonNode {
 public:
  /// `log`, if given, records every member read through at(key), also by the nodes derived from this one.
  JsonNode(const nlohmann::json& value, std::string path, const std::string& source, ReadLog* log = nullptr)
      : value_(&value), path_(std::move(path)), source_(&source), log_(log) {}

  [[noreturn]] void fail(const std::string& reason) const;

  const std::string& path() const { return path_; }
  const nlohmann::json& raw() const { return *value_; }
  bool has(const char* key) const;
  /// A required member of an object.
  JsonNode at(const char* key) const;
  /// An element of an array.
  JsonNode at(std::size_t index) const;
  /// Array length; fails unless an array (of `expected` elements when ≥ 0).
  std::size_t array_size(long expected = -1) const;
  void require_object() const;

  double number() const;           // finite number
  double positive() const;         // finite, > 0
  double non_negative() const;     // finite, ≥ 0
  double within(double lo, double hi, const char* unit) const;  // finite, in [lo, hi]
  int integer() const;
  bool boolean() const;
  std::string string() const;
  Eigen::Vector3d vec3() const;    // array of 3 finite numbers
  Eigen::Vector3d unit_vec3() const;  // non-zero, returned normalised

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* source_;
  ReadLog* log_;
};

/// A member name as a JSON-pointer token (RFC 6901: "~" → "~0", "/" → "~1").
std::string escape_token(const std::string& key);
/// Reads a whole file; fails with DataError(source = path) if unreadable.
std::string read_text_file(const std::string& path);
/// The file name part of a path (what errors name).
std::string file_label(const std::string& path);

}  // namespace soccerbiped::detail
