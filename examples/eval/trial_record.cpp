#include "trial_record.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/json_text.hpp"

namespace soccerbiped::eval {
namespace {

constexpr const char* kSchema = "soccerbiped.eval-trial/1";

template <typename T>
T get(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw DataError(where, fmt::format("/{}", key), "missing");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw DataError(where, fmt::format("/{}", key), fmt::format("wrong type ({})", it->type_name()));
  }
}

}  // namespace

std::string to_json_line(const TrialRecord& r) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [key, value] : r.metrics)
    metrics[key] = value && std::isfinite(*value) ? nlohmann::json(*value) : nlohmann::json(nullptr);
  // nlohmann::json keeps object keys sorted, so equal records give equal lines.
  const nlohmann::json j = {{"schema", kSchema},
                            {"family", r.family},
                            {"backend", r.backend},
                            {"trial", r.trial},
                            {"trials", r.trials},
                            {"base_seed", r.base_seed},
                            {"seed", r.seed},
                            {"params", r.params},
                            {"metrics", metrics},
                            {"success", r.success},
                            {"fell", r.fell},
                            {"sim_time", r.sim_time},
                            {"wall_time", r.wall_time},
                            {"real_time_factor", r.real_time_factor()},
                            {"report", r.report},
                            {"details", r.details},
                            {"replay", r.replay},
                            {"non_finite", r.non_finite}};
  return j.dump();
}

TrialRecord record_from_json_line(const std::string& line, const std::string& where) {
  const nlohmann::json j = parse_json_text(line, where);
  const auto schema = j.is_object() ? j.find("schema") : j.end();
  if (!j.is_object() || schema == j.end() || !schema->is_string() || schema->get<std::string>() != kSchema)
    throw DataError(where, "/schema", fmt::format("not a trial record (expected schema \"{}\")", kSchema));
  TrialRecord r;
  r.family = get<std::string>(j, "family", where);
  r.backend = get<std::string>(j, "backend", where);
  r.trial = get<int>(j, "trial", where);
  r.trials = get<int>(j, "trials", where);
  if (r.trials <= 0 || r.trial < 0 || r.trial >= r.trials)
    throw DataError(where, "/trial", fmt::format("trial {} outside [0, {})", r.trial, r.trials));
  r.base_seed = get<std::uint64_t>(j, "base_seed", where);
  r.seed = get<std::uint32_t>(j, "seed", where);
  r.params = get<nlohmann::json>(j, "params", where);
  const auto metrics = get<nlohmann::json>(j, "metrics", where);
  if (!metrics.is_object()) throw DataError(where, "/metrics", "expected an object");
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    if (it->is_null()) r.metrics[it.key()] = std::nullopt;
    else if (it->is_number()) r.metrics[it.key()] = it->get<double>();
    else throw DataError(where, "/metrics/" + it.key(), "expected a number or null");
  }
  r.success = get<bool>(j, "success", where);
  r.fell = get<bool>(j, "fell", where);
  r.sim_time = get<double>(j, "sim_time", where);
  r.wall_time = get<double>(j, "wall_time", where);
  r.report = get<nlohmann::json>(j, "report", where);
  r.details = get<nlohmann::json>(j, "details", where);
  r.replay = get<std::string>(j, "replay", where);
  // Added later: records written before it have none.
  if (j.contains("non_finite")) r.non_finite = get<std::vector<std::string>>(j, "non_finite", where);
  return r;
}

std::vector<TrialRecord> read_records(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  std::vector<TrialRecord> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(record_from_json_line(line, fmt::format("{}:{}", path, n)));
  }
  return out;
}

void sort_records(std::vector<TrialRecord>* records, const std::vector<std::string>& backend_order) {
  const auto rank = [&](const std::string& b) {
    const auto it = std::find(backend_order.begin(), backend_order.end(), b);
    return static_cast<std::size_t>(it - backend_order.begin());
  };
  std::stable_sort(records->begin(), records->end(), [&](const TrialRecord& a, const TrialRecord& b) {
    return std::make_tuple(rank(a.backend), a.backend, a.family, a.trial) <
           std::make_tuple(rank(b.backend), b.backend, b.family, b.trial);
  });
}

}  // namespace soccerbiped::eval
