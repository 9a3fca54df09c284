#include "ranges.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/json_text.hpp"

namespace soccerbiped {
extern const char* const kEvalRangesJson;  // generated from ranges.json
}

namespace soccerbiped::eval {
namespace {

constexpr const char* kSchema = "soccerbiped.eval-ranges/1";

std::string file_label(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string type_name(const nlohmann::json& j) { return j.type_name(); }

}  // namespace

RangesSection::RangesSection(std::shared_ptr<const nlohmann::json> document, std::string path, std::string source)
    : document_(std::move(document)), path_(std::move(path)), source_(std::move(source)) {
  value_ = &document_->at(nlohmann::json::json_pointer(path_));
  if (!value_->is_object()) fail("", fmt::format("expected an object, got {}", type_name(*value_)));
}

void RangesSection::fail(const std::string& key, const std::string& reason) const {
  throw DataError(source_, key.empty() ? path_ : path_ + "/" + key, reason);
}

void RangesSection::allow_only(std::initializer_list<const char*> known) const {
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = it.key().rfind('_', 0) == 0;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(it.key(), fmt::format("unknown key (expected one of: {})", list));
    }
  }
}

const nlohmann::json& RangesSection::member(const char* key) const {
  const auto it = value_->find(key);
  if (it == value_->end()) fail(key, "missing");
  return *it;
}

double RangesSection::number(const char* key) const {
  const nlohmann::json& v = member(key);
  if (!v.is_number()) fail(key, fmt::format("expected a number, got {}", type_name(v)));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

bool RangesSection::has(const char* key) const { return value_->contains(key); }

std::string RangesSection::text(const char* key) const {
  const nlohmann::json& v = member(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", type_name(v)));
  return v.get<std::string>();
}

double RangesSection::positive(const char* key) const {
  const double x = number(key);
  if (!(x > 0)) fail(key, fmt::format("must be > 0, got {}", x));
  return x;
}

Range RangesSection::range(const char* key, double min, double max) const {
  const std::vector<double> v = numbers(key, min, max);
  if (v.size() != 2) fail(key, fmt::format("expected [lower, upper], got {} numbers", v.size()));
  if (v[0] > v[1]) fail(key, fmt::format("lower {} > upper {}", v[0], v[1]));
  return {v[0], v[1]};
}

std::vector<double> RangesSection::numbers(const char* key, double min, double max) const {
  const nlohmann::json& v = member(key);
  if (!v.is_array() || v.empty()) fail(key, fmt::format("expected a non-empty array of numbers, got {}", type_name(v)));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = fmt::format("{}/{}", key, i);
    if (!v[i].is_number()) fail(at, fmt::format("expected a number, got {}", type_name(v[i])));
    const double x = v[i].get<double>();
    if (!std::isfinite(x) || x < min || x > max) fail(at, fmt::format("must be in [{}, {}], got {}", min, max, x));
    out.push_back(x);
  }
  return out;
}

RangesFile RangesFile::parse(const std::string& text, const std::string& source) {
  auto doc = std::make_shared<nlohmann::json>(parse_json_text(text, source));
  if (!doc->is_object()) throw DataError(source, "", "expected a JSON object");
  const auto schema = doc->find("schema");
  if (schema == doc->end() || !schema->is_string() || schema->get<std::string>() != kSchema)
    throw DataError(source, "/schema", fmt::format("expected \"{}\"", kSchema));
  return RangesFile(std::move(doc), source);
}

RangesFile RangesFile::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, file_label(path));
}

RangesFile RangesFile::builtin() { return parse(kEvalRangesJson, "ranges.json (built in)"); }

void RangesFile::allow_only_families(const std::vector<std::string>& families) const {
  for (auto it = document_->begin(); it != document_->end(); ++it) {
    const std::string& key = it.key();
    if (key == "schema" || key.rfind('_', 0) == 0) continue;
    if (std::find(families.begin(), families.end(), key) == families.end())
      throw DataError(source_, "/" + key, fmt::format("unknown family (known: {})", fmt::join(families, ", ")));
  }
}

RangesFile RangesFile::with_overrides(const std::string& family, const nlohmann::json& values,
                                      const std::string& source) const {
  if (!values.is_object()) throw DataError(source, "", "expected an object of " + family + " ranges");
  section(family);  // the family must have a section to override
  auto doc = std::make_shared<nlohmann::json>(*document_);
  for (auto it = values.begin(); it != values.end(); ++it) (*doc)[family][it.key()] = it.value();
  return RangesFile(std::move(doc), source);
}

RangesSection RangesFile::section(const std::string& family) const {
  const nlohmann::json::json_pointer pointer("/" + family);
  if (!document_->contains(pointer)) throw DataError(source_, "/" + family, "missing (no ranges for this family)");
  return RangesSection(document_, "/" + family, source_);
}

}  // namespace soccerbiped::eval
