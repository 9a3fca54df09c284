// Compares two soccerbiped reports field by field: numbers to a relative
// tolerance, everything else exactly; wall-clock fields are ignored.
// Usage: soccerbiped_golden_compare GOLDEN.json ACTUAL.json
// Exit 0 when they agree, 1 with one line per differing field, 2 bad input.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

constexpr double kRelativeTolerance = 1e-9;
constexpr double kAbsoluteFloor = 1e-12;  // numbers this close to zero count as equal
const std::set<std::string> kIgnored{"wall_time", "real_time_factor"};

bool numbers_agree(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) <= std::max(kRelativeTolerance * scale, kAbsoluteFloor);
}

void compare(const json& golden, const json& actual, const std::string& path, std::vector<std::string>* diffs) {
  if (golden.is_number() && actual.is_number()) {
    const double a = golden.get<double>(), b = actual.get<double>();
    if (!numbers_agree(a, b)) diffs->push_back(path + ": " + golden.dump() + " -> " + actual.dump());
    return;
  }
  if (golden.type() != actual.type()) {
    diffs->push_back(path + ": " + golden.dump() + " -> " + actual.dump());
    return;
  }
  if (golden.is_object()) {
    for (auto it = golden.begin(); it != golden.end(); ++it) {
      if (kIgnored.count(it.key())) continue;
      const std::string p = path + "/" + it.key();
      if (!actual.contains(it.key())) diffs->push_back(p + ": missing");
      else compare(it.value(), actual.at(it.key()), p, diffs);
    }
    for (auto it = actual.begin(); it != actual.end(); ++it)
      if (!golden.contains(it.key()) && !kIgnored.count(it.key())) diffs->push_back(path + "/" + it.key() + ": new field");
    return;
  }
  if (golden.is_array()) {
    if (golden.size() != actual.size())
      diffs->push_back(path + ": " + std::to_string(golden.size()) + " -> " + std::to_string(actual.size()) + " entries");
    for (std::size_t i = 0; i < std::min(golden.size(), actual.size()); ++i)
      compare(golden[i], actual[i], path + "/" + std::to_string(i), diffs);
    return;
  }
  if (golden != actual) diffs->push_back(path + ": " + golden.dump() + " -> " + actual.dump());
}

json read(const char* path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string(path) + ": cannot open file for reading");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string(path) + ": not valid JSON: " + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s GOLDEN.json ACTUAL.json\n", argv[0]);
    return 2;
  }
  try {
    std::vector<std::string> diffs;
    compare(read(argv[1]), read(argv[2]), "", &diffs);
    for (const std::string& d : diffs) std::printf("%s\n", d.c_str());
    if (!diffs.empty()) std::printf("%zu field(s) differ from %s\n", diffs.size(), argv[1]);
    return diffs.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
