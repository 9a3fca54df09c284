#include "candidate_runs.hpp"

#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "batch.hpp"
#include "families.hpp"
#include "ranges.hpp"
#include "run_overrides.hpp"
#include "slurm_launcher.hpp"
#include "text_file.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"

namespace soccerbiped::optimize {
namespace {

namespace fs = std::filesystem;

std::vector<eval::TrialRecord> run_local(const Study& study, const CandidateFiles& files, std::uint64_t seed,
                                         const StepSettings& step, int trials, int jobs,
                                         const BackendRegistry& backends) {
  eval::BatchPlan plan;
  plan.family = &eval::find_family(study.family);
  plan.trial = plan.family->configure(study.ranges.section(study.family), eval::RunSettings{});
  plan.backends = study.engines;
  plan.trials = trials;
  plan.base_seed = seed;
  plan.jobs = jobs;
  plan.overrides.balance = study.balance;
  plan.overrides.dt = step.dt;
  plan.overrides.solver = step.solver;
  plan.overrides.solver_iterations = step.solver_iterations;
  plan.overrides.walk_json = files.walk_json;
  plan.overrides.walk_path = "candidate walk file";
  if (!files.skill_json.empty()) plan.overrides.skill = parse_soccer_controller(files.skill_json, "candidate skill file");
  return eval::run_batch(plan, backends);
}

std::vector<eval::TrialRecord> run_slurm(const Study& study, const CandidateFiles& files, std::uint64_t seed,
                                         const StepSettings& step, int trials, const Launcher& launcher,
                                         const BackendRegistry& backends, const fs::path& dir) {
  fs::create_directories(dir);
  eval::SlurmLaunch l;
  l.program = launcher.eval_program;
  l.run_args = {"run", "--family", study.family, "--trials", std::to_string(trials), "--backend",
                fmt::format("{}", fmt::join(study.engines, ",")), "--seed", std::to_string(seed)};
  if (!study.balance.empty()) l.run_args.insert(l.run_args.end(), {"--balance", study.balance});
  if (step.dt) l.run_args.insert(l.run_args.end(), {"--dt", fmt::format("{}", *step.dt)});
  l.run_args.insert(l.run_args.end(), {"--solver", step.solver});
  if (step.solver_iterations > 0)
    l.run_args.insert(l.run_args.end(), {"--solver-iterations", std::to_string(step.solver_iterations)});
  write_text_file(dir / "ranges.json", study.ranges.text(), "--out");
  l.run_args.insert(l.run_args.end(), {"--ranges", (dir / "ranges.json").string()});
  write_text_file(dir / "walk.json", files.walk_json, "--out");
  l.run_args.insert(l.run_args.end(), {"--walk-controller", (dir / "walk.json").string()});
  if (!files.skill_json.empty()) {
    write_text_file(dir / "skill.json", files.skill_json, "--out");
    l.run_args.insert(l.run_args.end(), {"--skill", (dir / "skill.json").string()});
  }
  l.trials = trials;
  l.tasks = launcher.slurm_tasks > 0 ? launcher.slurm_tasks : std::min(trials, 64);
  l.cpus_per_task = launcher.slurm_cpus;
  l.sbatch_args = launcher.sbatch_args;
  l.work_dir = (dir / fmt::format("seed-{}", seed)).string();
  std::vector<eval::TrialRecord> records = eval::run_on_slurm(l, backends.names());
  fs::remove_all(l.work_dir);  // kept only when it failed, for its logs
  return records;
}

// The loaders' verdict on a candidate's files before any trial runs, with
// "candidate" in the error's source (the search scores such a candidate as infeasible).
void check_candidate(const Study& study, const CandidateFiles& files) {
  const CharacterModel model = study.balance == "capture-point" ? human_feet_character() : default_character();
  parse_walk_controller(files.walk_json, "candidate walk file", model);
  if (!files.skill_json.empty()) parse_soccer_controller(files.skill_json, "candidate skill file");
}

}  // namespace

std::vector<eval::TrialRecord> run_candidate(const Study& study, const CandidateFiles& files,
                                             const std::vector<std::uint64_t>& seeds, int trials,
                                             const StepSettings& step, const Launcher& launcher,
                                             const BackendRegistry& backends, const std::string& files_dir) {
  check_candidate(study, files);
  std::vector<eval::TrialRecord> records;
  for (std::uint64_t seed : seeds) {
    std::vector<eval::TrialRecord> part = launcher.slurm
                                              ? run_slurm(study, files, seed, step, trials, launcher, backends, files_dir)
                                              : run_local(study, files, seed, step, trials, launcher.jobs, backends);
    records.insert(records.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  }
  return records;
}

std::string sibling_eval_program() {
  const fs::path eval = fs::path(eval::this_executable()).parent_path() / "soccerbiped-eval";
  if (::access(eval.c_str(), X_OK) != 0)
    throw DataError("--launcher", "slurm", fmt::format("{}: soccerbiped-eval not found beside this program", eval.string()));
  return eval.string();
}

}  // namespace soccerbiped::optimize
