#pragma once
// The optimisation's history, one JSON line per evaluated candidate after a
// header line holding the study: what was tried, what it scored, per engine.
// Written (and flushed) as each evaluation ends, so an interrupted run loses
// no finished evaluation; a resumed run reads it back and replays them.

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "objective.hpp"
#include "study.hpp"

namespace soccerbiped::optimize {

struct Evaluation {
  int index = 0;          ///< 0-based over the whole run
  int generation = 0;     ///< 0: the initial population (candidate 0: the base files)
  int candidate = 0;      ///< within the generation
  std::vector<double> x;  ///< the parameters, in their own units, in the study's order
  Score score;
  /// A re-evaluation: the index of the search evaluation it runs again on the
  /// study's re-evaluation seeds (its generation is the last + 1); -1 for a search evaluation.
  int reevaluates = -1;
  std::string error;      ///< why the candidate could not be run (its objective is then kInfeasible)
  double wall_time = 0.0; ///< [s]
};

/// The objective of a candidate whose files the loaders refuse.
constexpr double kInfeasible = 1e9;

nlohmann::json evaluation_to_json(const Study& study, const Evaluation& e);

class HistoryFile {
 public:
  /// Creates `path` with its header; with `resume`, reads the evaluations
  /// already in it instead (keeping every complete line, dropping a partial
  /// last one) and appends after them. Throws DataError when the file is
  /// another study's (a different number of generations is the same study:
  /// resuming with more extends a finished run), or unreadable.
  HistoryFile(const std::string& path, const Study& study, bool resume);
  ~HistoryFile();
  HistoryFile(const HistoryFile&) = delete;
  HistoryFile& operator=(const HistoryFile&) = delete;

  void append(const Evaluation& e);
  const std::vector<Evaluation>& resumed() const { return resumed_; }

 private:
  const Study& study_;
  std::FILE* file_ = nullptr;
  std::vector<Evaluation> resumed_;
};

/// Every evaluation of a history file (for plots and summaries).
std::vector<Evaluation> read_history(const std::string& path, const Study& study);

}  // namespace soccerbiped::optimize
