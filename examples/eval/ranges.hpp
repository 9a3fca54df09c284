#pragma once
// The randomisation ranges file (JSON, schema "soccerbiped.eval-ranges/1"):
// one object per family holding its parameter ranges, so the spread of the
// trials can be changed without recompiling. Every error names the file, the
// JSON pointer and the reason, e.g. "ranges.json: /walk-push/force: lower 500 > upper 100".

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace soccerbiped::eval {

/// A closed interval [lower, upper] of finite numbers; lower == upper fixes the value.
struct Range {
  double lower = 0.0;
  double upper = 0.0;
};

/// One family's object in the ranges file. Reading a key checks its type and
/// throws DataError naming source and path.
class RangesSection {
 public:
  RangesSection(std::shared_ptr<const nlohmann::json> document, std::string path, std::string source);

  /// Fails on any key not in `known` (catches typos that would silently use
  /// defaults); keys starting with '_' are comments.
  void allow_only(std::initializer_list<const char*> known) const;
  bool has(const char* key) const;         ///< the key is present (for optional keys)
  std::string text(const char* key) const;  ///< a string
  double number(const char* key) const;    ///< finite
  double positive(const char* key) const;  ///< finite, > 0
  /// [lower, upper] with lower <= upper, both within [min, max].
  Range range(const char* key, double min, double max) const;
  /// A non-empty array of finite numbers within [min, max].
  std::vector<double> numbers(const char* key, double min, double max) const;

  /// Throws DataError for `key` of this section (empty key: the section itself).
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json& member(const char* key) const;

  std::shared_ptr<const nlohmann::json> document_;
  const nlohmann::json* value_;
  std::string path_;
  std::string source_;
};

class RangesFile {
 public:
  /// Reads and parses `path`; throws DataError if unreadable or malformed.
  static RangesFile load(const std::string& path);
  /// The ranges shipped with the program (examples/eval/ranges.json).
  static RangesFile builtin();
  /// Parses `text`; `source` names it in errors.
  static RangesFile parse(const std::string& text, const std::string& source);

  /// Fails on a top-level key that is neither "schema", a comment ('_...') nor
  /// one of `families` (a misspelt family would otherwise go unnoticed).
  void allow_only_families(const std::vector<std::string>& families) const;
  /// The section of `family`; throws DataError if the file has none.
  RangesSection section(const std::string& family) const;
  /// This file with keys of `family`'s section replaced or added from
  /// `values` (an object); `source` names the result in errors. The family's
  /// configure checks the keys and their values.
  RangesFile with_overrides(const std::string& family, const nlohmann::json& values, const std::string& source) const;
  /// The whole file as JSON text (for another process's --ranges).
  std::string text() const { return document_->dump(2) + "\n"; }
  const std::string& source() const { return source_; }

 private:
  RangesFile(std::shared_ptr<const nlohmann::json> document, std::string source)
      : document_(std::move(document)), source_(std::move(source)) {}
  std::shared_ptr<const nlohmann::json> document_;
  std::string source_;
};

}  // namespace soccerbiped::eval
