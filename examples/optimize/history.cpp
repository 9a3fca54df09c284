#include "history.hpp"

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/json_text.hpp"
#include "text_file.hpp"

namespace soccerbiped::optimize {
namespace {

using nlohmann::json;

constexpr const char* kSchema = "soccerbiped.optimize-history/1";

json header(const Study& study) { return {{"schema", kSchema}, {"study", study.document}}; }

Evaluation evaluation_from_json(const Study& study, const json& j, const std::string& where) {
  Evaluation e;
  try {
    e.index = j.at("evaluation").get<int>();
    e.generation = j.at("generation").get<int>();
    e.candidate = j.at("candidate").get<int>();
    for (const Parameter& p : study.parameters) e.x.push_back(j.at("x").at(p.name).get<double>());
    e.score.objective = j.at("objective").get<double>();
    for (const auto& [engine, s] : j.at("engines").items())
      e.score.engines[engine] = {s.at("statistic").is_null() ? std::nan("") : s.at("statistic").get<double>(),
                                 s.at("fall_rate").get<double>(), s.at("success_rate").get<double>(),
                                 s.at("trials").get<int>()};
    if (j.contains("error")) e.error = j.at("error").get<std::string>();
    if (j.contains("reevaluates")) e.reevaluates = j.at("reevaluates").get<int>();
    e.wall_time = j.at("wall_time").get<double>();
  } catch (const json::exception& ex) {
    throw DataError(where, "", fmt::format("not an evaluation of this study's history: {}", ex.what()));
  }
  return e;
}

// The complete lines of a history: its header must hold exactly this study.
std::vector<std::string> complete_lines(const std::string& path, const Study& study) {
  const std::string all = read_text_file(path);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = all.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(all.substr(start, end - start));
  if (lines.empty()) throw DataError(path, "", "empty history (no header line)");
  // The number of generations may differ: it only says where the run stops,
  // so a run can be cut short or extended.
  const auto comparable = [](json h) {
    h["study"]["budget"].erase("generations");
    return h;
  };
  const json found = parse_json_text(lines.front(), path + ":1");
  if (!found.is_object() || !found.contains("study") || !found["study"].contains("budget") ||
      comparable(found) != comparable(header(study)))
    throw DataError(path, "", fmt::format("a history of another study (or of another version of {})", study.source));
  return lines;
}

}  // namespace

json evaluation_to_json(const Study& study, const Evaluation& e) {
  json x = json::object();
  for (std::size_t i = 0; i < study.parameters.size(); ++i) x[study.parameters[i].name] = e.x[i];
  json engines = json::object();
  for (const auto& [engine, s] : e.score.engines)
    engines[engine] = {{"statistic", std::isfinite(s.statistic) ? json(s.statistic) : json(nullptr)},
                       {"fall_rate", s.fall_rate},
                       {"success_rate", s.success_rate},
                       {"trials", s.trials}};
  json j = {{"evaluation", e.index}, {"generation", e.generation}, {"candidate", e.candidate}, {"x", x},
            {"objective", e.score.objective}, {"engines", engines}};
  if (!e.error.empty()) j["error"] = e.error;
  if (e.reevaluates >= 0) j["reevaluates"] = e.reevaluates;
  j["wall_time"] = e.wall_time;
  return j;
}

HistoryFile::HistoryFile(const std::string& path, const Study& study, bool resume) : study_(study) {
  std::vector<std::string> kept;
  if (resume) {
    kept = complete_lines(path, study);
    for (std::size_t i = 1; i < kept.size(); ++i)
      resumed_.push_back(
          evaluation_from_json(study, parse_json_text(kept[i], fmt::format("{}:{}", path, i + 1)), fmt::format("{}:{}", path, i + 1)));
    kept.front() = header(study).dump();  // the budget it now runs to
  } else {
    kept.push_back(header(study).dump());
  }
  // Rewritten from its complete lines: a line cut short by an interruption goes.
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw DataError("--out", path, "cannot open file for writing");
  for (const std::string& line : kept) std::fprintf(file_, "%s\n", line.c_str());
  std::fflush(file_);
}

HistoryFile::~HistoryFile() {
  if (file_) std::fclose(file_);
}

void HistoryFile::append(const Evaluation& e) {
  std::fprintf(file_, "%s\n", evaluation_to_json(study_, e).dump().c_str());
  std::fflush(file_);
}

std::vector<Evaluation> read_history(const std::string& path, const Study& study) {
  const std::vector<std::string> lines = complete_lines(path, study);
  std::vector<Evaluation> out;
  for (std::size_t i = 1; i < lines.size(); ++i)
    out.push_back(evaluation_from_json(study, parse_json_text(lines[i], fmt::format("{}:{}", path, i + 1)),
                                       fmt::format("{}:{}", path, i + 1)));
  return out;
}

}  // namespace soccerbiped::optimize
