#include "study.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "families.hpp"
#include "text_file.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/json_text.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"

namespace soccerbiped::optimize {
namespace {

using nlohmann::json;

// Reads one study document, every error naming the file and the JSON path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw DataError(source_, path, reason);
  }

  void allow_only(const json& object, const std::string& path, const std::set<std::string>& keys) const {
    if (!object.is_object()) fail(path, "expected an object");
    for (const auto& [key, value] : object.items())
      if (!keys.count(key)) fail(path + "/" + key, fmt::format("unknown field (known: {})", fmt::join(keys, ", ")));
  }

  const json& field(const json& object, const std::string& path, const std::string& key) const {
    if (!object.contains(key)) fail(path + "/" + key, "missing");
    return object.at(key);
  }

  std::string text(const json& object, const std::string& path, const std::string& key,
                   const char* fallback = nullptr) const {
    if (!object.contains(key) && fallback) return fallback;
    const json& v = field(object, path, key);
    if (!v.is_string()) fail(path + "/" + key, "expected a string");
    return v.get<std::string>();
  }

  double number(const json& object, const std::string& path, const std::string& key,
                std::optional<double> fallback = std::nullopt) const {
    if (!object.contains(key) && fallback) return *fallback;
    const json& v = field(object, path, key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path + "/" + key, "expected a finite number");
    return v.get<double>();
  }

  int whole(const json& object, const std::string& path, const std::string& key, int lowest, int highest,
            std::optional<int> fallback = std::nullopt) const {
    if (!object.contains(key) && fallback) return *fallback;
    const double v = number(object, path, key);
    if (v != std::floor(v) || v < lowest || v > highest)
      fail(path + "/" + key, fmt::format("expected a whole number in [{}, {}], got {}", lowest, highest, v));
    return static_cast<int>(v);
  }

  std::vector<std::uint64_t> seeds(const json& object, const std::string& path, const std::string& key,
                                   bool required) const {
    if (!object.contains(key) && !required) return {};
    const json& v = field(object, path, key);
    if (!v.is_array() || v.empty()) fail(path + "/" + key, "expected a non-empty array of seeds");
    std::vector<std::uint64_t> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number_unsigned()) fail(fmt::format("{}/{}/{}", path, key, i), "expected a whole number >= 0");
      out.push_back(v[i].get<std::uint64_t>());
    }
    return out;
  }

 private:
  std::string source_;
};

Statistic parse_statistic(const Reader& r, const std::string& name, const std::string& path) {
  static const std::vector<std::pair<std::string, Statistic>> names = {
      {"success_rate", Statistic::kSuccessRate}, {"fraction_within", Statistic::kFractionWithin},
      {"median", Statistic::kMedian},           {"mean", Statistic::kMean},
      {"min", Statistic::kMin},                 {"max", Statistic::kMax},
      {"quantile", Statistic::kQuantile}};
  for (const auto& [n, s] : names)
    if (n == name) return s;
  r.fail(path, fmt::format("unknown statistic '{}' (known: success_rate, fraction_within, median, mean, min, max, "
                           "quantile)",
                           name));
}

Objective parse_objective(const Reader& r, const json& j, const eval::FamilyDef& family) {
  const std::string p = "/objective";
  r.allow_only(j, p, {"statistic", "metric", "bound", "quantile", "absolute", "missing", "goal", "fall_penalty",
                      "engines"});
  Objective o;
  o.statistic = parse_statistic(r, r.text(j, p, "statistic"), p + "/statistic");
  if (o.statistic != Statistic::kSuccessRate) {
    o.metric = r.text(j, p, "metric");
    std::vector<std::string> known;
    for (const eval::Metric& m : family.metrics) known.push_back(m.key);
    if (std::find(known.begin(), known.end(), o.metric) == known.end())
      r.fail(p + "/metric", fmt::format("'{}' is not a metric of the {} family (known: {})", o.metric, family.name,
                                        fmt::join(known, ", ")));
  } else if (j.contains("metric")) {
    r.fail(p + "/metric", "success_rate takes no metric");
  }
  if (o.statistic == Statistic::kFractionWithin) {
    o.bound = r.number(j, p, "bound");
    if (!(o.bound >= 0)) r.fail(p + "/bound", fmt::format("must be >= 0, got {}", o.bound));
  }
  if (o.statistic == Statistic::kQuantile) {
    o.quantile = r.number(j, p, "quantile");
    if (!(o.quantile >= 0 && o.quantile <= 1)) r.fail(p + "/quantile", fmt::format("must be in [0, 1], got {}", o.quantile));
  }
  if (j.contains("absolute")) {
    if (!j["absolute"].is_boolean()) r.fail(p + "/absolute", "expected true or false");
    o.absolute = j["absolute"].get<bool>();
  }
  const std::string missing = r.text(j, p, "missing", "skip");
  if (missing != "skip" && missing != "worst")
    r.fail(p + "/missing", fmt::format("expected skip or worst, got '{}'", missing));
  if (missing == "worst" && o.statistic == Statistic::kSuccessRate)
    r.fail(p + "/missing", "success_rate takes no metric, so nothing can be missing");
  o.missing_is_worst = missing == "worst";
  const std::string goal = r.text(j, p, "goal");
  if (goal != "maximize" && goal != "minimize") r.fail(p + "/goal", fmt::format("expected maximize or minimize, got '{}'", goal));
  o.maximize = goal == "maximize";
  o.fall_penalty = r.number(j, p, "fall_penalty", 0.0);
  if (o.fall_penalty < 0) r.fail(p + "/fall_penalty", fmt::format("must be >= 0, got {}", o.fall_penalty));
  const std::string engines = r.text(j, p, "engines", "sum");
  if (engines != "sum" && engines != "worst") r.fail(p + "/engines", fmt::format("expected sum or worst, got '{}'", engines));
  o.worst_engine = engines == "worst";
  return o;
}

// The base file of a role: a path relative to the study's folder, or the built-in file.
std::string base_text(const Reader& r, const Study& s, const std::string& file, const std::string& role,
                      const eval::FamilyDef& family, const std::string& study_dir) {
  if (!file.empty() && file != "builtin") {
    const std::string path = file.front() == '/' ? file : study_dir + file;
    return read_text_file(path, s.source + ": /files/" + role);
  }
  if (role == "walk") return s.balance == "capture-point" ? capture_point_walk_controller_json() : default_walk_controller_json();
  if (family.skill == "kick") return default_kick_controller_json();
  if (family.skill == "dribble") return default_dribble_controller_json();
  r.fail("/files/skill", fmt::format("the {} family runs no skill", family.name));
}

Parameter parse_parameter(const Reader& r, const json& j, const std::string& p, const Study& s) {
  r.allow_only(j, p, {"name", "file", "pointer", "lower", "upper"});
  Parameter q;
  const std::string file = r.text(j, p, "file");
  if (file != "walk" && file != "skill") r.fail(p + "/file", fmt::format("expected walk or skill, got '{}'", file));
  q.file = file == "walk" ? FileRole::kWalk : FileRole::kSkill;
  const std::string pointer = r.text(j, p, "pointer");
  try {
    q.pointer = json::json_pointer(pointer);
  } catch (const json::exception&) {
    r.fail(p + "/pointer", fmt::format("'{}' is not a JSON pointer (RFC 6901, e.g. /kick/reference_speed)", pointer));
  }
  if (file == "skill" && s.skill_text.empty()) r.fail(p + "/file", fmt::format("the {} family runs no skill", s.family));
  const json base = parse_json_text(file == "walk" ? s.walk_text : s.skill_text, file + " file");
  if (!base.contains(q.pointer))
    r.fail(p + "/pointer", fmt::format("{} does not exist in the {} file", pointer, file));
  if (!base.at(q.pointer).is_number())
    r.fail(p + "/pointer", fmt::format("{} in the {} file is not a number", pointer, file));
  q.base = base.at(q.pointer).get<double>();
  q.name = r.text(j, p, "name", pointer.c_str());
  q.lower = r.number(j, p, "lower");
  q.upper = r.number(j, p, "upper");
  if (!(q.lower < q.upper)) r.fail(p, fmt::format("bounds reversed or empty: lower {} >= upper {}", q.lower, q.upper));
  return q;
}

std::vector<std::string> parse_engines(const Reader& r, const json& engines, const std::vector<std::string>& known) {
  if (!engines.is_array() || engines.empty()) r.fail("/engines", "expected a non-empty array of engine names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const std::string e = engines[i].is_string() ? engines[i].get<std::string>() : "";
    if (std::find(known.begin(), known.end(), e) == known.end())
      r.fail(fmt::format("/engines/{}", i),
             fmt::format("unknown engine '{}' (built: {})", engines[i].dump(), fmt::join(known, ", ")));
    if (std::find(out.begin(), out.end(), e) != out.end())
      r.fail(fmt::format("/engines/{}", i), fmt::format("'{}' is listed twice", e));
    out.push_back(e);
  }
  return out;
}

// dt, solver and solver_iterations of the object at `at`; each defaults to the shipped setting.
StepSettings parse_step(const Reader& r, const json& j, const std::string& at) {
  StepSettings step;
  if (j.contains("dt")) {
    const double dt = r.number(j, at, "dt");
    if (!(dt >= 1e-5 && dt <= 0.01)) r.fail(at + "/dt", fmt::format("must be in [1e-05, 0.01] s, got {}", dt));
    step.dt = dt;
  }
  step.solver = r.text(j, at, "solver", "exact");
  if (step.solver != "exact" && step.solver != "iterative")
    r.fail(at + "/solver", fmt::format("expected exact or iterative, got '{}'", step.solver));
  step.solver_iterations = r.whole(j, at, "solver_iterations", 1, 10000, 0);
  return step;
}

// Held-out seeds judge the result: none of them may be a seed searched on.
void parse_held_out(const Reader& r, const json& h, Study* s) {
  r.allow_only(h, "/held_out", {"seeds", "trials", "dt", "solver", "solver_iterations"});
  s->held_out_step = parse_step(r, h, "/held_out");
  s->held_out_seeds = r.seeds(h, "/held_out", "seeds", true);
  s->held_out_trials = r.whole(h, "/held_out", "trials", 1, 100000);
  for (std::size_t i = 0; i < s->held_out_seeds.size(); ++i)
    if (std::find(s->seeds.begin(), s->seeds.end(), s->held_out_seeds[i]) != s->seeds.end())
      r.fail(fmt::format("/held_out/seeds/{}", i),
             fmt::format("seed {} is also optimised on: held-out seeds must be others", s->held_out_seeds[i]));
}

// Re-evaluation seeds must be fresh: neither searched on nor held out.
void parse_reevaluation(const Reader& r, const json& h, Study* s) {
  r.allow_only(h, "/reevaluate", {"top", "seeds"});
  s->reevaluate_top = r.whole(h, "/reevaluate", "top", 1, s->population);
  s->reevaluation_seeds = r.seeds(h, "/reevaluate", "seeds", true);
  for (std::size_t i = 0; i < s->reevaluation_seeds.size(); ++i) {
    const std::uint64_t seed = s->reevaluation_seeds[i];
    const auto in = [&](const std::vector<std::uint64_t>& v) { return std::find(v.begin(), v.end(), seed) != v.end(); };
    if (in(s->seeds) || in(s->held_out_seeds))
      r.fail(fmt::format("/reevaluate/seeds/{}", i),
             fmt::format("seed {} is also searched on or held out: re-evaluation seeds must be others", seed));
  }
}

// The budget (generations ≥ 1 after the initial one; pagmo's CMA-ES needs ≥ 5 candidates) and CMA-ES's settings.
void parse_search(const Reader& r, const json& j, Study* s) {
  const json& budget = r.field(j, "", "budget");
  r.allow_only(budget, "/budget", {"generations", "population"});
  s->generations = r.whole(budget, "/budget", "generations", 1, 100000);
  s->population = r.whole(budget, "/budget", "population", 5, 10000);
  const json cmaes = j.contains("cmaes") ? j["cmaes"] : json::object();
  r.allow_only(cmaes, "/cmaes", {"sigma0", "seed"});
  s->sigma0 = r.number(cmaes, "/cmaes", "sigma0", 0.2);
  if (!(s->sigma0 > 0 && s->sigma0 <= 1)) r.fail("/cmaes/sigma0", fmt::format("must be in (0, 1], got {}", s->sigma0));
  s->search_seed = static_cast<std::uint32_t>(r.whole(cmaes, "/cmaes", "seed", 0, 2147483647, 0));
}

}  // namespace

Study parse_study(const std::string& text, const std::string& source, const std::vector<std::string>& known_engines) {
  const Reader r(source);
  Study s;
  s.source = source;
  s.document = parse_json_text(text, source);
  const json& j = s.document;
  r.allow_only(j, "", {"schema", "name", "description", "family", "engines", "trials", "seeds", "held_out", "dt",
                       "balance", "solver", "solver_iterations", "ranges", "files", "reevaluate", "parameters",
                       "objective", "budget", "cmaes"});
  if (r.text(j, "", "schema") != "soccerbiped.study/1") r.fail("/schema", "expected \"soccerbiped.study/1\"");
  s.name = r.text(j, "", "name");
  s.family = r.text(j, "", "family");
  const eval::FamilyDef* family = nullptr;
  for (const eval::FamilyDef& f : eval::families())
    if (f.name == s.family) family = &f;
  if (!family) r.fail("/family", fmt::format("unknown family '{}'", s.family));
  s.engines = parse_engines(r, r.field(j, "", "engines"), known_engines);
  s.trials = r.whole(j, "", "trials", 1, 100000);
  s.seeds = r.seeds(j, "", "seeds", true);
  if (j.contains("held_out")) parse_held_out(r, j["held_out"], &s);
  s.step = parse_step(r, j, "");
  if (j.contains("ranges")) {
    s.ranges = eval::RangesFile::builtin().with_overrides(s.family, j["ranges"], source + ": /ranges");
    family->configure(s.ranges.section(s.family), eval::RunSettings{});  // its checks, now rather than at the first run
  }
  s.balance = r.text(j, "", "balance", "");
  if (!s.balance.empty() && s.balance != "simbicon" && s.balance != "capture-point")
    r.fail("/balance", fmt::format("expected simbicon or capture-point, got '{}'", s.balance));

  const std::string dir = source.find('/') == std::string::npos ? "" : source.substr(0, source.rfind('/') + 1);
  const json files = j.contains("files") ? j["files"] : json::object();
  r.allow_only(files, "/files", {"walk", "skill"});
  s.walk_base = r.text(files, "/files", "walk", "");
  s.skill_base = r.text(files, "/files", "skill", "");
  s.walk_text = base_text(r, s, s.walk_base, "walk", *family, dir);
  if (!family->skill.empty() || !s.skill_base.empty()) s.skill_text = base_text(r, s, s.skill_base, "skill", *family, dir);

  const json& params = r.field(j, "", "parameters");
  if (!params.is_array() || params.empty()) r.fail("/parameters", "expected a non-empty array");
  for (std::size_t i = 0; i < params.size(); ++i)
    s.parameters.push_back(parse_parameter(r, params[i], fmt::format("/parameters/{}", i), s));
  s.objective = parse_objective(r, r.field(j, "", "objective"), *family);

  parse_search(r, j, &s);
  if (j.contains("reevaluate")) parse_reevaluation(r, j["reevaluate"], &s);
  return s;
}

Study load_study(const std::string& path, const std::vector<std::string>& known_engines) {
  return parse_study(read_text_file(path), path, known_engines);
}

CandidateFiles candidate_files(const Study& study, const std::vector<double>& x) {
  json walk = parse_json_text(study.walk_text, "walk file");
  json skill = study.skill_text.empty() ? json() : parse_json_text(study.skill_text, "skill file");
  for (std::size_t i = 0; i < study.parameters.size(); ++i) {
    const Parameter& p = study.parameters[i];
    (p.file == FileRole::kWalk ? walk : skill)[p.pointer] = x[i];
  }
  return {walk.dump(2) + "\n", skill.is_null() ? "" : skill.dump(2) + "\n"};
}

void use_held_out_seeds(Study* study, const std::vector<std::uint64_t>& seeds, const std::string& where) {
  const auto in = [](const std::vector<std::uint64_t>& list, std::uint64_t seed) {
    return std::find(list.begin(), list.end(), seed) != list.end();
  };
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (in(study->seeds, seeds[i]) || in(study->reevaluation_seeds, seeds[i]))
      throw DataError(where, "", fmt::format("seed {} is searched or re-evaluated on by {}: held-out seeds must be others",
                                             seeds[i], study->source));
    if (std::find(seeds.begin(), seeds.begin() + static_cast<std::ptrdiff_t>(i), seeds[i]) != seeds.begin() + static_cast<std::ptrdiff_t>(i))
      throw DataError(where, "", fmt::format("seed {} is listed twice", seeds[i]));
  }
  study->held_out_seeds = seeds;
}

}  // namespace soccerbiped::optimize
