#pragma once
// The search: pagmo2's CMA-ES over the study's parameters, each scaled to
// [0, 1] across its bounds (so one step size fits them all), started from
// the base files' values. Generation 0 is the base (candidate 0) and
// population − 1 draws around it; every later generation is one CMA-ES step.
//
// pagmo2 2.18's CMA-ES evaluates one candidate at a time (it takes no batch
// evaluator), so the parallelism is inside an evaluation: its trials run on
// the local workers or as a Slurm array job. Islands (several CMA-ES runs
// that migrate) would change the algorithm, and their results would depend
// on the number of islands; parallel trials give the same history whatever
// the number of workers.

#include <functional>
#include <string>
#include <vector>

#include "candidate_runs.hpp"
#include "history.hpp"
#include "study.hpp"

namespace soccerbiped::optimize {

struct SearchOptions {
  std::string out_dir;         ///< history.jsonl, history.svg, best-walk.json / best-skill.json, best.json
  bool resume = false;         ///< continue from out_dir/history.jsonl
  Launcher launcher;
};

struct SearchResult {
  std::vector<Evaluation> evaluations;
  int best = 0;                ///< index of the lowest objective (the first of equals)
};

SearchResult run_search(const Study& study, const SearchOptions& options, const BackendRegistry& backends);

}  // namespace soccerbiped::optimize
