#include "model/json_reader.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::detail {
namespace {

const char* type_label(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

}  // namespace

void ReadLog::reject_unread(const nlohmann::json& doc, const std::string& source) const { check(doc, "", source); }

void ReadLog::check(const nlohmann::json& value, const std::string& path, const std::string& source) const {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string child = path + "/" + escape_token(it.key());
      // Documentation: free text, as in the eval's ranges file.
      if (it.key() == "description" || it.key().rfind('_', 0) == 0) continue;
      if (!read_.count({&value, it.key()}))
        throw DataError(source, child, fmt::format("unknown field '{}' (misspelt, or not part of this format)", it.key()));
      check(*it, child, source);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) check(value[i], path + "/" + std::to_string(i), source);
  }
}

void JsonNode::fail(const std::string& reason) const {
  throw DataError(*source_, path_.empty() ? "/" : path_, reason);
}

void JsonNode::require_object() const {
  if (!value_->is_object()) fail(fmt::format("expected an object, got {}", type_label(*value_)));
}

bool JsonNode::has(const char* key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(const char* key) const {
  require_object();
  auto it = value_->find(key);
  if (it == value_->end()) fail(fmt::format("missing field '{}'", key));
  if (log_) log_->mark(value_, key);
  return JsonNode(*it, path_ + "/" + escape_token(key), *source_, log_);
}

JsonNode JsonNode::at(std::size_t index) const {
  array_size();
  if (index >= value_->size()) fail(fmt::format("index {} out of range", index));
  return JsonNode((*value_)[index], path_ + "/" + std::to_string(index), *source_, log_);
}

std::size_t JsonNode::array_size(long expected) const {
  if (!value_->is_array()) fail(fmt::format("expected an array, got {}", type_label(*value_)));
  if (expected >= 0 && value_->size() != static_cast<std::size_t>(expected))
    fail(fmt::format("expected {} elements, got {}", expected, value_->size()));
  return value_->size();
}

double JsonNode::number() const {
  if (!value_->is_number()) fail(fmt::format("expected a number, got {}", type_label(*value_)));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

double JsonNode::positive() const {
  const double x = number();
  if (!(x > 0.0)) fail(fmt::format("must be > 0, got {}", x));
  return x;
}

double JsonNode::non_negative() const {
  const double x = number();
  if (!(x >= 0.0)) fail(fmt::format("must be >= 0, got {}", x));
  return x;
}

double JsonNode::within(double lo, double hi, const char* unit) const {
  const double x = number();
  if (!(x >= lo && x <= hi)) fail(fmt::format("must be in [{}, {}] {}, got {}", lo, hi, unit, x));
  return x;
}

int JsonNode::integer() const {
  if (!value_->is_number_integer())
    fail(fmt::format("expected an integer, got {}", type_label(*value_)));
  constexpr auto kMin = std::numeric_limits<int>::min();
  constexpr auto kMax = std::numeric_limits<int>::max();
  const bool fits = value_->is_number_unsigned() ? value_->get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax)
                                                 : value_->get<std::int64_t>() >= kMin && value_->get<std::int64_t>() <= kMax;
  if (!fits) fail(fmt::format("integer {} outside [{}, {}]", value_->dump(), kMin, kMax));
  return value_->get<int>();
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail(fmt::format("expected a boolean, got {}", type_label(*value_)));
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail(fmt::format("expected a string, got {}", type_label(*value_)));
  return value_->get<std::string>();
}

Eigen::Vector3d JsonNode::vec3() const {
  array_size(3);
  return {at(std::size_t{0}).number(), at(1).number(), at(2).number()};
}

Eigen::Vector3d JsonNode::unit_vec3() const {
  const Eigen::Vector3d v = vec3();
  const double norm = v.stableNorm();  // no overflow to inf for components near 1e308
  if (norm < 1e-9) fail("axis must be non-zero");
  return v / norm;
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw DataError(path, "", "could not read the file");
  return ss.str();
}

std::string file_label(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos || slash + 1 == path.size()) return path;  // "x.json", or a directory's "a/"
  return path.substr(slash + 1);
}

}  // namespace soccerbiped::detail
