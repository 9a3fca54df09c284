#include "search.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "history_plot.hpp"
#include "progress.hpp"
#include "text_file.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::optimize {
namespace {

namespace fs = std::filesystem;

// Evaluates candidates in the order CMA-ES asks for them, keeps the history
// and the best files. A resumed run answers the evaluations its history holds
// from there, after checking CMA-ES asked for the same candidate.
class Evaluator {
 public:
  Evaluator(const Study& study, const SearchOptions& options, const BackendRegistry& backends)
      : study_(study),
        options_(options),
        backends_(backends),
        history_((fs::path(options.out_dir) / "history.jsonl").string(), study, options.resume),
        bar_(study.name, (study.generations + 1) * study.population + study.reevaluate_top + (study.reevaluate_top > 0),
             stderr, "evaluations") {}

  double evaluate(const std::vector<double>& unit) {
    Evaluation e;
    e.index = static_cast<int>(done_.size());
    e.generation = e.index / study_.population;
    e.candidate = e.index % study_.population;
    for (std::size_t i = 0; i < unit.size(); ++i) {
      const Parameter& p = study_.parameters[i];
      e.x.push_back(p.lower + unit[i] * (p.upper - p.lower));
    }
    record(&e);
    if (e.score.objective < done_[best_].score.objective) best_ = e.index;
    if (e.index == best_) write_best();
    if (e.candidate == study_.population - 1) write_history_svg(study_, done_, fs::path(options_.out_dir) / "history.svg");
    return e.score.objective;
  }

  // After the search: the best distinct candidates again, on fresh seeds, and
  // the base with them (when it is not one of them) so that the result is
  // judged against it on equal terms; the best there becomes the result, which
  // may be the base.
  void reevaluate_top() {
    if (study_.reevaluate_top == 0) return;
    std::vector<const Evaluation*> ranked;
    for (const Evaluation& e : done_)
      if (e.error.empty() && std::none_of(ranked.begin(), ranked.end(), [&](const Evaluation* r) { return r->x == e.x; }))
        ranked.push_back(&e);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Evaluation* a, const Evaluation* b) { return a->score.objective < b->score.objective; });
    ranked.resize(std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(study_.reevaluate_top)));
    std::vector<Evaluation> chosen;  // copies: recording appends to done_
    for (const Evaluation* r : ranked) chosen.push_back(*r);
    if (chosen.empty()) return;  // every candidate was refused: the base stays the result
    const Evaluation& base = done_.front();
    if (std::none_of(chosen.begin(), chosen.end(), [&](const Evaluation& c) { return c.x == base.x; }))
      chosen.push_back(base);
    int best = -1;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      Evaluation e;
      e.index = static_cast<int>(done_.size());
      e.generation = study_.generations + 1;
      e.candidate = static_cast<int>(k);
      e.x = chosen[k].x;
      e.reevaluates = chosen[k].index;
      record(&e);
      if (best < 0 || e.score.objective < done_[best].score.objective) best = e.index;
    }
    best_ = best;
    write_best();
  }

  SearchResult result() {
    bar_.finish();
    return {done_, best_};
  }
  int count() const { return static_cast<int>(done_.size()); }

 private:
  // Runs an evaluation, or takes it from the history being resumed (checking
  // it is the same candidate), and keeps it.
  void record(Evaluation* e) {
    if (e->index < static_cast<int>(history_.resumed().size())) {
      const Evaluation& old = history_.resumed()[e->index];
      if (old.x != e->x || old.reevaluates != e->reevaluates)
        throw DataError(options_.out_dir + "/history.jsonl", "",
                        fmt::format("evaluation {} is not the candidate this study asks for now (was the study "
                                    "or the program changed?): cannot resume",
                                    e->index));
      *e = old;
    } else {
      run(e);
      history_.append(*e);
    }
    done_.push_back(*e);
    bar_.update(e->index + 1);
  }

  void run(Evaluation* e) {
    const auto start = std::chrono::steady_clock::now();
    const CandidateFiles files = candidate_files(study_, e->x);
    try {
      const fs::path dir = fs::path(options_.out_dir) / "runs" / fmt::format("evaluation-{}", e->index);
      e->score = score_records(study_.objective, study_.engines,
                               run_candidate(study_, files, e->reevaluates < 0 ? study_.seeds : study_.reevaluation_seeds,
                                             study_.trials, study_.step, options_.launcher, backends_, dir.string()));
      if (options_.launcher.slurm) fs::remove_all(dir);
    } catch (const DataError& error) {
      // A candidate inside the bounds whose file the loaders refuse (a window
      // turned inside out, say): CMA-ES learns to avoid it.
      if (error.source().find("candidate") == std::string::npos) throw;
      e->error = error.what();
      e->score.objective = kInfeasible;
    }
    e->wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void write_best() const {
    const Evaluation& b = done_[best_];
    const CandidateFiles files = candidate_files(study_, b.x);
    const fs::path dir(options_.out_dir);
    write_text_file(dir / "best-walk.json", files.walk_json, "--out");
    if (!files.skill_json.empty()) write_text_file(dir / "best-skill.json", files.skill_json, "--out");
    write_text_file(dir / "best.json", evaluation_to_json(study_, b).dump(2) + "\n", "--out");
  }

  const Study& study_;
  const SearchOptions& options_;
  const BackendRegistry& backends_;
  HistoryFile history_;
  eval::ProgressBar bar_;
  std::vector<Evaluation> done_;
  int best_ = 0;
};

// pagmo's user-defined problem: the unit box, one objective. pagmo copies
// it, so the evaluator is shared.
struct StudyProblem {
  std::shared_ptr<Evaluator> evaluator;
  std::size_t dimension = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& unit) const { return {evaluator->evaluate(unit)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  std::string get_name() const { return "soccerbiped study"; }
};

// Generation 0: the base values, and population − 1 normal draws around them
// (step sigma0 in unit coordinates, clipped to the box), from the study's seed.
void fill_initial_population(const Study& study, pagmo::population* pop) {
  std::vector<double> base;
  for (const Parameter& p : study.parameters) base.push_back(std::clamp((p.base - p.lower) / (p.upper - p.lower), 0.0, 1.0));
  pop->push_back(base);
  std::mt19937_64 rng(study.search_seed);
  std::normal_distribution<double> normal(0.0, study.sigma0);
  for (int k = 1; k < study.population; ++k) {
    std::vector<double> u = base;
    for (double& v : u) v = std::clamp(v + normal(rng), 0.0, 1.0);
    pop->push_back(u);
  }
}

}  // namespace

SearchResult run_search(const Study& study, const SearchOptions& options, const BackendRegistry& backends) {
  std::error_code error;
  fs::create_directories(options.out_dir, error);
  if (error || !fs::is_directory(options.out_dir)) throw DataError("--out", options.out_dir, "cannot create directory");
  auto evaluator = std::make_shared<Evaluator>(study, options, backends);
  pagmo::problem problem(StudyProblem{evaluator, study.parameters.size()});
  pagmo::population pop(problem, 0u, study.search_seed);
  fill_initial_population(study, &pop);
  // One generation per evolve, keeping CMA-ES's state between them (memory);
  // ftol = xtol = 0 so a flat generation of a noisy objective never stops it.
  pagmo::algorithm cmaes(pagmo::cmaes(1u, -1, -1, -1, -1, study.sigma0, 0.0, 0.0, true, true, study.search_seed));
  for (int g = 1; g <= study.generations; ++g) {
    pop = cmaes.evolve(pop);
    if (evaluator->count() != (g + 1) * study.population)
      throw std::runtime_error(fmt::format("CMA-ES made {} evaluations by generation {}, expected {}",
                                           evaluator->count(), g, (g + 1) * study.population));
  }
  evaluator->reevaluate_top();
  return evaluator->result();
}

}  // namespace soccerbiped::optimize
