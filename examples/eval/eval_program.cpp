// soccerbiped-eval: seeded, randomised batches of a scenario family on one or
// every engine, in parallel, with success tables (issue 7).
//   soccerbiped-eval run --family walk-push --trials 40 --backend all --out runs.jsonl
//   soccerbiped-eval merge shard0.jsonl shard1.jsonl --out all.jsonl
//   soccerbiped-eval check soak/*.jsonl
//   soccerbiped-eval run --family kick --trials 100 --backend ode,bullet --launcher slurm
// Exit status: 0 every trial ran (whatever its outcome), 1 a trial could not
// be run (its error is printed) or, for check, a trial blew up or wrote a
// non-finite number, 2 bad input, 3 internal error (please report).

#include <sys/resource.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "batch.hpp"
#include "example_cli.hpp"
#include "families.hpp"
#include "progress.hpp"
#include "ranges.hpp"
#include "soccerbiped_programs/cli_values.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/programs/programs.hpp"
#include "slurm_launcher.hpp"
#include "summary.hpp"

using namespace soccerbiped;
using namespace soccerbiped::eval;

namespace {

// The programs' range of --dt (a trial's replay must run): coarser than 100 Hz
// is no control step of this walk, finer than 100 kHz no use needs.
constexpr double kMinEvalDt = 1e-5, kMaxEvalDt = 0.01;

struct RunOptions {
  std::string family, backend = "ode", ranges_path, out_path, shard = "0/1";
  int trials = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::uint64_t seed = 0;
  std::optional<double> duration;
  std::string balance;
  std::string contact = "engine";
  std::optional<double> dt;
  std::string solver = "exact";
  int solver_iterations = 0;
  std::optional<double> gain_scale;
  std::string fel;  // "", on or off
  std::string walk_controller, skill;
  std::string launcher = "local";
  int slurm_tasks = 0;  // 0: one per trial, at most 64
  int slurm_cpus = 1;
  std::string slurm_dir;
  std::vector<std::string> sbatch_args;
};

// The "run" arguments that make a Slurm task run the same trials as `o`.
std::vector<std::string> task_run_args(const RunOptions& o) {
  std::vector<std::string> a = {"run", "--family", o.family, "--trials", std::to_string(o.trials),
                                "--backend", o.backend, "--seed", std::to_string(o.seed), "--contact", o.contact};
  const auto add = [&](const char* option, const std::string& value) {
    if (!value.empty()) a.insert(a.end(), {option, value});
  };
  add("--ranges", o.ranges_path);
  add("--balance", o.balance);
  add("--walk-controller", o.walk_controller);
  add("--skill", o.skill);
  if (o.duration) add("--duration", fmt::format("{}", *o.duration));  // the shortest text that reads back the same
  if (o.dt) add("--dt", fmt::format("{}", *o.dt));
  add("--solver", o.solver);
  if (o.solver_iterations > 0) add("--solver-iterations", std::to_string(o.solver_iterations));
  if (o.gain_scale) add("--gain-scale", fmt::format("{}", *o.gain_scale));
  add("--fel", o.fel);
  return a;
}

std::vector<TrialRecord> run_with_slurm(const RunOptions& o, const BatchPlan& plan, const BackendRegistry& backends,
                                        ProgressBar* bar) {
  if (o.shard != "0/1") throw DataError("--shard", o.shard, "is chosen by --launcher slurm (one shard per task)");
  if (o.slurm_tasks < 0) throw DataError("--slurm-tasks", "", fmt::format("must be >= 0, got {}", o.slurm_tasks));
  if (o.slurm_cpus <= 0) throw DataError("--slurm-cpus", "", fmt::format("must be > 0, got {}", o.slurm_cpus));
  SlurmLaunch l;
  l.program = this_executable();
  l.run_args = task_run_args(o);
  l.trials = plan.trials;
  l.tasks = o.slurm_tasks > 0 ? o.slurm_tasks : std::min(plan.trials, 64);
  l.cpus_per_task = o.slurm_cpus;
  l.sbatch_args = o.sbatch_args;
  const bool own_dir = o.slurm_dir.empty();
  l.work_dir = own_dir ? fmt::format("soccerbiped-slurm-{}", ::getpid()) : o.slurm_dir;
  std::vector<TrialRecord> records = run_on_slurm(l, backends.names(), [&](int done) { bar->update(done); });
  if (own_dir) std::filesystem::remove_all(l.work_dir);  // kept only when it failed, for its logs
  bar->update(static_cast<int>(records.size()));
  return records;
}

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw DataError("--out", path, "cannot open file for writing");
  return out;
}

// Peak resident set of this process and of its largest worker [MiB].
std::pair<double, double> peak_rss_mib() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return {self.ru_maxrss / 1024.0, children.ru_maxrss / 1024.0};  // KiB on Linux
}

// "all", one engine, or a comma-separated list of them (in the registry's order).
std::vector<std::string> engines_of(const std::string& option, const BackendRegistry& backends) {
  const std::vector<std::string> built = backends.names();
  if (option == "all") return built;
  std::vector<std::string> named;
  std::stringstream list(option);
  for (std::string name; std::getline(list, name, ',');) {
    if (!backends.contains(name))
      throw DataError("--backend", option,
                      fmt::format("unknown backend '{}' (built: {}, or all)", name, fmt::join(built, ", ")));
    if (std::find(named.begin(), named.end(), name) == named.end()) named.push_back(name);
  }
  if (named.empty()) throw DataError("--backend", option, "names no backend");
  std::vector<std::string> engines;
  for (const std::string& name : built)
    if (std::find(named.begin(), named.end(), name) != named.end()) engines.push_back(name);
  return engines;
}

RunOverrides run_overrides(const RunOptions& o, const FamilyDef& family) {
  RunOverrides r;
  if (!o.balance.empty() && o.balance != "simbicon" && o.balance != "capture-point")
    throw DataError("--balance", o.balance, "unknown balance strategy (expected simbicon or capture-point)");
  r.balance = o.balance;
  r.contact = parse_contact_model(o.contact, "--contact");
  if (o.dt) {
    if (!(*o.dt >= kMinEvalDt && *o.dt <= kMaxEvalDt))
      throw DataError("--dt", "", fmt::format("must be in [{}, {}] s, got {}", kMinEvalDt, kMaxEvalDt, *o.dt));
    r.dt = o.dt;
  }
  r.solver = o.solver;
  r.solver_iterations = o.solver_iterations;
  if (o.gain_scale) {
    if (!(*o.gain_scale > 0 && *o.gain_scale <= kMaxGainScale))
      throw DataError("--gain-scale", "", fmt::format("must be in (0, {}], got {}", kMaxGainScale, *o.gain_scale));
    r.gain_scale = o.gain_scale;
  }
  if (o.fel == "on") r.fel = true;
  else if (o.fel == "off") r.fel = false;
  else if (!o.fel.empty()) throw DataError("--fel", o.fel, "expected on or off");
  WorldConfig probe;
  apply_solver_options(o.solver, o.solver_iterations, &probe);  // bad values fail here, not in every trial
  if (!o.skill.empty() && family.skill.empty())
    throw DataError("--skill", o.skill, fmt::format("the {} family runs no skill (only the walk)", family.name));
  load_override_files(o.walk_controller, o.skill, &r);
  return r;
}

int run_command(const RunOptions& o, const BackendRegistry& backends) {
  BatchPlan plan;
  plan.family = &find_family(o.family);
  if (o.trials <= 0) throw DataError("--trials", "", fmt::format("must be > 0, got {}", o.trials));
  if (o.trials > 1000000) throw DataError("--trials", "", fmt::format("must be <= 1000000, got {}", o.trials));
  if (o.jobs <= 0) throw DataError("--jobs", "", fmt::format("must be > 0, got {}", o.jobs));
  plan.backends = engines_of(o.backend, backends);
  plan.shard = parse_shard(o.shard);
  RunSettings settings;
  if (o.duration) settings.duration = require_positive(*o.duration, "--duration");
  if (o.duration && *o.duration > kMaxScenarioDuration)
    throw DataError("--duration", "", fmt::format("must be <= {} s, got {}", kMaxScenarioDuration, *o.duration));
  const RangesFile ranges = o.ranges_path.empty() ? RangesFile::builtin() : RangesFile::load(o.ranges_path);
  std::vector<std::string> known;
  for (const FamilyDef& f : families()) known.push_back(f.name);
  ranges.allow_only_families(known);
  plan.trial = plan.family->configure(ranges.section(plan.family->name), settings);
  plan.trials = o.trials;
  plan.base_seed = o.seed;
  plan.jobs = o.jobs;
  plan.overrides = run_overrides(o, *plan.family);
  std::ofstream out;
  if (!o.out_path.empty()) out = open_output(o.out_path);

  if (o.launcher != "local" && o.launcher != "slurm")
    throw DataError("--launcher", o.launcher, "unknown launcher (expected local or slurm)");
  const int total = static_cast<int>(batch_jobs(plan).size());
  if (total == 0) std::fprintf(stderr, "soccerbiped-eval: shard %s holds none of the %d trials\n", o.shard.c_str(), o.trials);
  ProgressBar bar(plan.family->name, total);
  const auto start = std::chrono::steady_clock::now();
  std::vector<TrialRecord> records;
  if (o.launcher == "slurm") {
    records = run_with_slurm(o, plan, backends, &bar);
    for (const TrialRecord& r : records)
      if (out.is_open()) out << to_json_line(r) << "\n";
  } else {
    records = run_batch(
        plan, backends,
        [&](const TrialRecord& r) {
          if (out.is_open()) out << to_json_line(r) << "\n" << std::flush;  // streamed: a crash keeps what is done
        },
        [&](int done, int) { bar.update(done); });
  }
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto [rss_self, rss_worker] = peak_rss_mib();
  const std::string workers = o.launcher == "slurm" ? fmt::format("Slurm ({} CPU per task)", o.slurm_cpus)
                                                    : fmt::format("{} jobs", std::max(1, std::min(o.jobs, total)));
  std::fprintf(stderr,
               "soccerbiped-eval: %d trials in %.1f s wall on %s (%.3f trials/s); peak RSS %.0f MiB, "
               "largest worker %.0f MiB\n",
               total, wall, workers.c_str(), wall > 0 ? total / wall : 0.0, rss_self, rss_worker);
  std::printf("%s", summary_tables(records).c_str());
  return 0;
}

// Every record once, runs not mixed, then the same order and tables as run.
int merge_command(const std::vector<std::string>& inputs, const std::string& out_path, const BackendRegistry& backends) {
  std::vector<TrialRecord> records;
  std::map<std::tuple<std::string, std::string, int>, std::string> seen;  // -> file
  std::map<std::string, std::pair<std::uint64_t, int>> run_of_family;     // -> (base seed, trials)
  for (const std::string& path : inputs) {
    for (TrialRecord& r : read_records(path)) {
      const auto key = std::make_tuple(r.family, r.backend, r.trial);
      if (seen.count(key))
        throw DataError(path, "",
                        fmt::format("trial {} of {} on {} is also in {}", r.trial, r.family, r.backend, seen[key]));
      seen[key] = path;
      find_family(r.family);
      const auto run_id = std::make_pair(r.base_seed, r.trials);
      const auto [it, fresh] = run_of_family.emplace(r.family, run_id);
      if (!fresh && it->second != run_id)
        throw DataError(path, "",
                        fmt::format("{} trials of seed {} (of {}) do not belong with those of seed {} (of {})",
                                    r.family, r.base_seed, r.trials, it->second.first, it->second.second));
      records.push_back(std::move(r));
    }
  }
  std::map<std::pair<std::string, std::string>, int> counts;
  for (const TrialRecord& r : records) ++counts[{r.family, r.backend}];
  for (const auto& [key, n] : counts)
    if (n != run_of_family[key.first].second)
      std::fprintf(stderr, "soccerbiped-eval: warning: %s on %s has %d of its %d trials\n", key.first.c_str(),
                   key.second.c_str(), n, run_of_family[key.first].second);
  sort_records(&records, backends.names());
  if (!out_path.empty()) {
    std::ofstream out = open_output(out_path);
    for (const TrialRecord& r : records) out << to_json_line(r) << "\n";
  }
  std::printf("%s", summary_tables(records).c_str());
  return 0;
}

// The soak's verdict: 0 when no trial blew up or wrote a non-finite number.
int check_command(const std::vector<std::string>& inputs) {
  std::vector<TrialRecord> records;
  for (const std::string& path : inputs)
    for (TrialRecord& r : read_records(path)) records.push_back(std::move(r));
  const Soundness s = soundness(records);
  std::printf("%s", s.table.c_str());
  for (const TrialRecord& r : records)
    for (const std::string& where : r.non_finite)
      std::fprintf(stderr, "soccerbiped-eval: %s trial %d on %s: non-finite number at %s\n", r.family.c_str(), r.trial,
                   r.backend.c_str(), where.c_str());
  if (s.trials == 0) throw DataError("check", "", "no trial records in the files given");
  return s.blow_ups == 0 && s.non_finite == 0 ? 0 : 1;
}

}  // namespace

namespace soccerbiped::programs {

int eval(const BackendRegistry& backends, int argc, char** argv) {
  CLI::App app("Seeded batch evaluation of the biped's skills: success tables per family and engine.",
               "soccerbiped-eval");
  app.require_subcommand(1);
  std::string families_list;
  for (const FamilyDef& f : families()) families_list += "\n  " + f.name + ": " + f.summary;

  RunOptions o;
  double duration = 0.0, dt = 0.0, gain_scale = 1.0;
  CLI::App* run = app.add_subcommand("run", "run N trials of a family; families:" + families_list);
  run->add_option("--family", o.family, "scenario family")->required();
  run->add_option("--trials", o.trials, "trials per engine (push-bisect: that many evenly spaced directions)")
      ->required();
  run->add_option("--backend", o.backend,
                  "engine: " + fmt::format("{}", fmt::join(backends.names(), "|")) + "|all, or a list: ode,bullet")
      ->capture_default_str();
  run->add_option("--jobs", o.jobs, "trials run in parallel, each in a worker process (default: hardware threads)")
      ->capture_default_str();
  run->add_option("--seed", o.seed, "base seed; trial i's generator derives from (seed, family, i)")
      ->capture_default_str();
  run->add_option("--ranges", o.ranges_path, "randomisation ranges (JSON; default: the built-in ranges.json)");
  run->add_option("--out", o.out_path, "write every trial's record as JSON lines to FILE");
  run->add_option("--shard", o.shard, "i/n: run only the trials with index % n == i")->capture_default_str();
  run->add_option("--duration", duration, "simulated time of each run [s] (default: the ranges file's)");
  run->add_option("--balance", o.balance,
                  "walk balance strategy: simbicon|capture-point (capture-point: the footstep walk on the "
                  "human-feet character; default: each family's built-in walk)");
  run->add_option("--contact", o.contact, "foot-ground contact: engine|penalty (the seed's penalty model)")
      ->capture_default_str();
  run->add_option("--dt", dt, "physics and control time step of every run [s] (default 1/2000)");
  run->add_option("--solver", o.solver, "contact solver: exact|iterative (ODE's QuickStep; cheaper, less exact)")
      ->capture_default_str();
  run->add_option("--solver-iterations", o.solver_iterations, "iterations of an iterative solver (default 50)");
  run->add_option("--gain-scale", gain_scale, "multiply every PD gain of every run (e.g. 0.6 for the seed's low gains)");
  run->add_option("--fel", o.fel, "feedback error learning in every run: on|off (default: the controller's)");
  run->add_option("--walk-controller", o.walk_controller, "walk controller file of every run (default built in)");
  run->add_option("--skill", o.skill, "skill file of the kick or dribble families (default built in)");
  run->add_option("--launcher", o.launcher,
                  "where the trials run: local (worker processes, --jobs) or slurm (an sbatch array job)")
      ->capture_default_str();
  run->add_option("--slurm-tasks", o.slurm_tasks, "slurm: array tasks, each a shard (default: one per trial, at most 64)");
  run->add_option("--slurm-cpus", o.slurm_cpus, "slurm: CPUs per task, and each task's --jobs")->capture_default_str();
  run->add_option("--slurm-dir", o.slurm_dir,
                  "slurm: directory for the job script, shards and logs, on a file system the nodes share "
                  "(default: a new one here, removed after a successful run)");
  run->add_option("--sbatch-arg", o.sbatch_args, "slurm: an extra sbatch option, e.g. --sbatch-arg=--partition=long; repeatable");

  CLI::App* merge = app.add_subcommand("merge", "combine the JSON lines of shards (or runs) into one table");
  std::vector<std::string> inputs;
  std::string merge_out;
  merge->add_option("files", inputs, "JSON-lines files written by run --out")->required();
  merge->add_option("--out", merge_out, "write the merged, sorted JSON lines to FILE");

  CLI::App* check = app.add_subcommand(
      "check", "soundness of recorded trials: falls, blow-ups, non-finite numbers; exit 1 if any blew up or was non-finite");
  std::vector<std::string> check_inputs;
  check->add_option("files", check_inputs, "JSON-lines files written by run --out")->required();

  return examples::guarded_main(app, argc, argv, [&]() -> int {
    try {
      if (*run) {
        if (run->count("--duration")) o.duration = duration;
        if (run->count("--dt")) o.dt = dt;
        if (run->count("--gain-scale")) o.gain_scale = gain_scale;
        return run_command(o, backends);
      }
      if (*check) return check_command(check_inputs);
      return merge_command(inputs, merge_out, backends);
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const DataError*>(&e)) throw;  // bad input: exit 2
      std::fprintf(stderr, "soccerbiped-eval: %s\n", e.what());
      return 1;
    }
  });
}

}  // namespace soccerbiped::programs
