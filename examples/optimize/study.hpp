#pragma once
// A study: what soccerbiped-optimize searches (named numbers in a walk or
// skill file, each a JSON pointer with bounds), how a candidate is judged
// (an eval family's trials on some seeds and engines, reduced to one
// objective), and how long to search (CMA-ES generations × population).
// Schema "soccerbiped.study/1"; a fully commented example is
// libsoccerbiped/docs/optimisation.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ranges.hpp"

namespace soccerbiped::optimize {

/// The file a parameter lives in: the walk controller of every run, or the
/// skill (kick.json, dribble.json) of a soccer family.
enum class FileRole { kWalk, kSkill };

struct Parameter {
  std::string name;        ///< shown in the history and plots; default: the pointer
  FileRole file = FileRole::kSkill;
  nlohmann::json::json_pointer pointer;  ///< into that file; must name a number of the base file
  double lower = 0.0, upper = 0.0;       ///< the search box
  double base = 0.0;                     ///< the base file's value
};

/// How one engine's records become a number.
enum class Statistic {
  kSuccessRate,     ///< fraction of trials with success
  kFractionWithin,  ///< fraction of trials with |metric| <= bound (a missing metric is outside)
  kMedian, kMean, kMin, kMax, kQuantile  ///< of the metric over the trials that have it (or see missing_is_worst)
};

struct Objective {
  Statistic statistic = Statistic::kSuccessRate;
  std::string metric;          ///< a metric key of the family (not for success_rate)
  double bound = 0.0;          ///< fraction_within
  double quantile = 0.5;       ///< quantile
  bool absolute = false;       ///< use |metric| (e.g. a signed error)
  /// A trial without the metric (a kick that never scored has no goal time)
  /// counts as the worst value there is, instead of being left out: the
  /// median time to goal of a batch where a third never score is not the
  /// median of the two thirds that did.
  bool missing_is_worst = false;
  bool maximize = true;
  /// Added per engine, times the fraction of trials that fell, to a minimised
  /// objective (subtracted from a maximised one).
  double fall_penalty = 0.0;
  /// Engines' scores combined by their sum, or by the worst of them.
  bool worst_engine = false;
};

/// The physics step and contact solver of a study's runs.
struct StepSettings {
  std::optional<double> dt;      ///< [s] (default: the eval's 1/2000)
  std::string solver = "exact";  ///< --solver: exact, iterative
  int solver_iterations = 0;     ///< --solver-iterations (0: the default)
};

struct Study {
  std::string source;          ///< the file it was read from (errors name it)
  std::string name;
  std::string family;
  std::vector<std::string> engines;
  int trials = 0;              ///< per engine and seed
  std::vector<std::uint64_t> seeds;          ///< optimised on
  std::vector<std::uint64_t> held_out_seeds; ///< for `validate` only, never during the search
  int held_out_trials = 0;
  /// After the search, the `reevaluate_top` best distinct candidates run again
  /// on these seeds and the best there is the result: the best of many noisy
  /// evaluations is partly luck (the winner's curse), and fresh seeds take it out.
  int reevaluate_top = 0;
  std::vector<std::uint64_t> reevaluation_seeds;
  /// The step of the search and re-evaluation runs (a search may run cheaper than what ships).
  StepSettings step;
  /// The step of the held-out runs: the shipped one unless held_out names its
  /// own, so that a verdict is about what would ship.
  StepSettings held_out_step;
  std::string balance;         ///< --balance of every run ("" default)
  /// The family's randomisation ranges with the study's "ranges" object over
  /// them (a push study may keep to the forces near the walk's limit); the
  /// built-in ranges when it has none. Every run of the study takes them.
  eval::RangesFile ranges = eval::RangesFile::builtin();
  std::string walk_base, skill_base;  ///< base files (empty: the built-in ones)
  std::string walk_text, skill_text;  ///< their text
  std::vector<Parameter> parameters;
  Objective objective;
  int generations = 0;         ///< CMA-ES generations after the initial population
  int population = 0;          ///< candidates per generation (>= 5, pagmo's CMA-ES)
  double sigma0 = 0.2;         ///< initial step, in units of each parameter's box
  std::uint32_t search_seed = 0;
  nlohmann::json document;     ///< the study as read (stored in the history's first line)
};

/// Reads and checks a study; throws DataError naming the file and the JSON
/// path: a pointer that names no number of its file, bounds reversed or not
/// around the base value, an empty budget, an unknown family, engine or metric.
Study load_study(const std::string& path, const std::vector<std::string>& known_engines);
Study parse_study(const std::string& json_text, const std::string& source,
                  const std::vector<std::string>& known_engines);

/// Validates on `seeds` instead of the study's held-out ones (a second, larger
/// validation); throws DataError naming `where` when one of them was searched
/// or re-evaluated on, or is listed twice.
void use_held_out_seeds(Study* study, const std::vector<std::uint64_t>& seeds, const std::string& where);

/// The walk and skill file texts with the candidate's values written in
/// (x in the parameters' order, in their own units).
struct CandidateFiles {
  std::string walk_json;   ///< the walk file of every run
  std::string skill_json;  ///< the skill file; empty for a walk family
};
CandidateFiles candidate_files(const Study& study, const std::vector<double>& x);

}  // namespace soccerbiped::optimize
