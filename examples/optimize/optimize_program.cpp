// soccerbiped-optimize: CMA-ES (pagmo2) over named numbers of the walk and
// skill files, each candidate judged by an eval family's trials.
//   soccerbiped-optimize run study.json --out DIR [--jobs 2 | --launcher slurm] [--resume]
//   soccerbiped-optimize validate study.json --candidate DIR
//   soccerbiped-optimize plot study.json --history DIR/history.jsonl --svg plot.svg
//   soccerbiped-optimize check study.json      (reads it; lists the parameters and their base values)
// Exit status: 0 done, 1 a run failed (a Slurm task, say), 2 bad input, 3 internal error.

#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "example_cli.hpp"
#include "history.hpp"
#include "history_plot.hpp"
#include "search.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/programs/programs.hpp"
#include "text_file.hpp"
#include "validation.hpp"

using namespace soccerbiped;
using namespace soccerbiped::optimize;

namespace {

struct LaunchOptions {
  std::string launcher = "local";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int slurm_tasks = 0, slurm_cpus = 1;
  std::vector<std::string> sbatch_args;
};

void add_launch_options(CLI::App* app, LaunchOptions* o) {
  app->add_option("--launcher", o->launcher, "where each candidate's trials run: local (--jobs workers) or slurm")
      ->capture_default_str();
  app->add_option("--jobs", o->jobs, "local: trials run in parallel (worker processes)")->capture_default_str();
  app->add_option("--slurm-tasks", o->slurm_tasks, "slurm: array tasks per evaluation (default: one per trial, at most 64)");
  app->add_option("--slurm-cpus", o->slurm_cpus, "slurm: CPUs per task")->capture_default_str();
  app->add_option("--sbatch-arg", o->sbatch_args, "slurm: an extra sbatch option; repeatable");
}

Launcher launcher_of(const LaunchOptions& o) {
  if (o.launcher != "local" && o.launcher != "slurm")
    throw DataError("--launcher", o.launcher, "unknown launcher (expected local or slurm)");
  if (o.jobs <= 0) throw DataError("--jobs", "", fmt::format("must be > 0, got {}", o.jobs));
  if (o.slurm_tasks < 0) throw DataError("--slurm-tasks", "", fmt::format("must be >= 0, got {}", o.slurm_tasks));
  if (o.slurm_cpus <= 0) throw DataError("--slurm-cpus", "", fmt::format("must be > 0, got {}", o.slurm_cpus));
  Launcher l;
  l.slurm = o.launcher == "slurm";
  l.jobs = o.jobs;
  l.slurm_tasks = o.slurm_tasks;
  l.slurm_cpus = o.slurm_cpus;
  l.sbatch_args = o.sbatch_args;
  if (l.slurm) l.eval_program = sibling_eval_program();
  return l;
}

// What the run found: the base (evaluation 0) against the best, per engine and parameter.
std::string summary(const Study& study, const SearchResult& r) {
  const Evaluation& best = r.evaluations[r.best];
  // With a re-evaluation stage both rows are its scores, on the same fresh seeds.
  const Evaluation* base = &r.evaluations.front();
  for (const Evaluation& e : r.evaluations)
    if (e.reevaluates == 0) base = &e;
  std::string md = fmt::format("### {}: {} evaluations, the best is evaluation {} (generation {})\n\n", study.name,
                               r.evaluations.size(), best.index, best.generation);
  if (best.reevaluates >= 0)
    md = fmt::format("### {}: {} evaluations; of the {} best and the base, re-evaluated on fresh seeds, the best is "
                     "search evaluation {}{} (both rows below are on the re-evaluation seeds)\n\n",
                     study.name, r.evaluations.size(), study.reevaluate_top, best.reevaluates,
                     best.reevaluates == 0 ? ", the base: the search found nothing better" : "");
  std::string heading = "| | objective (minimised) |", rule = "|---|---|";
  for (const std::string& engine : study.engines) {
    heading += fmt::format(" {} statistic | {} falls |", engine, engine);
    rule += "---|---|";
  }
  md += heading + "\n" + rule + "\n";
  for (const auto& [label, e] : {std::pair<const char*, const Evaluation*>{"base", base}, {"best", &best}}) {
    md += fmt::format("| {} | {:.4g} |", label, e->score.objective);
    for (const std::string& engine : study.engines) {
      const auto it = e->score.engines.find(engine);
      md += it == e->score.engines.end()
                ? " – | – |"
                : fmt::format(" {:.4g} | {:.0f}% |", it->second.statistic, 100 * it->second.fall_rate);
    }
    md += "\n";
  }
  md += "\n| parameter | base | best | bounds |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < study.parameters.size(); ++i) {
    const Parameter& p = study.parameters[i];
    md += fmt::format("| {} | {:.6g} | {:.6g} | [{:.6g}, {:.6g}] |\n", p.name, base->x[i], best.x[i], p.lower, p.upper);
  }
  return md;
}

}  // namespace

int main(int argc, char** argv) {
  BackendRegistry backends;
  programs::register_builtin_backends(backends);
  CLI::App app("CMA-ES over the numbers of walk and skill files, judged by seeded eval trials.", "soccerbiped-optimize");
  app.require_subcommand(1);

  std::string study_path, out_dir, candidate_dir;
  bool resume = false;
  LaunchOptions launch;
  CLI::App* run = app.add_subcommand("run", "search: writes DIR/history.jsonl, history.svg, best.json, best-*.json");
  run->add_option("study", study_path, "study file (schema soccerbiped.study/1)")->required();
  run->add_option("--out", out_dir, "output directory")->required();
  run->add_flag("--resume", resume, "continue from DIR/history.jsonl (its finished evaluations are not run again)");
  add_launch_options(run, &launch);

  CLI::App* check = app.add_subcommand("validate", "the base and a candidate on the study's held-out seeds");
  check->add_option("study", study_path, "study file")->required();
  check->add_option("--candidate", candidate_dir, "a run's output directory (its best-walk.json, best-skill.json)")->required();
  std::vector<std::uint64_t> other_seeds;
  int other_trials = 0;
  check->add_option("--seeds", other_seeds,
                    "held-out seeds instead of the study's (a second validation; never a seed searched or "
                    "re-evaluated on)")->delimiter(',');
  check->add_option("--trials", other_trials, "held-out trials per engine and seed instead of the study's")
      ->check(CLI::Range(1, 100000));
  add_launch_options(check, &launch);

  std::string history_path, svg_path;
  CLI::App* plot = app.add_subcommand("plot", "an SVG plot of a history (run writes one as it goes)");
  plot->add_option("study", study_path, "study file")->required();
  plot->add_option("--history", history_path, "history.jsonl of a run of that study")->required();
  plot->add_option("--svg", svg_path, "the SVG file to write")->required();

  CLI::App* dry = app.add_subcommand("check", "read a study and list its parameters with their base values");
  dry->add_option("study", study_path, "study file")->required();

  return examples::guarded_main(app, argc, argv, [&]() -> int {
    Study study = load_study(study_path, backends.names());
    std::string validation_dir = candidate_dir + "/validation";
    if (!other_seeds.empty()) {
      use_held_out_seeds(&study, other_seeds, "--seeds");
      validation_dir += fmt::format("-{}", fmt::join(other_seeds, "-"));  // beside the study's, not over it
    }
    if (other_trials > 0) study.held_out_trials = other_trials;
    if (*dry) {
      std::printf("%s: %s on %zu engine(s), %d trials × %zu seed(s) per candidate, %d evaluations\n", study.name.c_str(),
                  study.family.c_str(), study.engines.size(), study.trials, study.seeds.size(),
                  (study.generations + 1) * study.population);
      for (const Parameter& p : study.parameters)
        std::printf("  %s = %g in [%g, %g]\n", p.name.c_str(), p.base, p.lower, p.upper);
      return 0;
    }
    if (*plot) {
      write_history_svg(study, read_history(history_path, study), svg_path);
      return 0;
    }
    const Launcher launcher = launcher_of(launch);
    try {
      if (*run) {
        const SearchResult r = run_search(study, {out_dir, resume, launcher}, backends);
        std::printf("%s", summary(study, r).c_str());
        return 0;
      }
      if (study.held_out_seeds.empty())
        throw DataError(study_path, "/held_out", "missing: validate needs held-out seeds");
      const std::filesystem::path dir(candidate_dir);
      CandidateFiles files{read_text_file(dir / "best-walk.json", "--candidate"), ""};
      if (!study.skill_text.empty()) files.skill_json = read_text_file(dir / "best-skill.json", "--candidate");
      std::printf("%s", validation_table(study, validate(study, files, launcher, backends, validation_dir)).c_str());
      return 0;
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const DataError*>(&e)) throw;  // bad input: exit 2
      std::fprintf(stderr, "soccerbiped-optimize: %s\n", e.what());
      return 1;
    }
  });
}
