// soccerbiped-eval: seeded, randomised batches of a scenario family on one or
// every engine, in parallel, with success tables (issue 7).
//   soccerbiped-eval run --family walk-push --trials 40 --backend all --out runs.jsonl
//   soccerbiped-eval merge shard0.jsonl shard1.jsonl --out all.jsonl
// Exit status: 0 every trial ran (whatever its outcome), 2 bad input.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "batch.hpp"
#include "example_cli.hpp"
#include "families.hpp"
#include "progress.hpp"
#include "ranges.hpp"
#include "soccerbiped/cli_values.hpp"
#include "soccerbiped/data_error.hpp"
#include "soccerbiped_builtin_backends.hpp"
#include "summary.hpp"

using namespace soccerbiped;
using namespace soccerbiped::eval;

namespace {

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw DataError("--out", path, "cannot open file for writing");
  return out;
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::vector<std::string> engines_of(const std::string& option) {
  const std::vector<std::string> built = builtin_backends().names();
  if (option == "all") return built;
  if (!builtin_backends().contains(option))
    throw DataError("--backend", option, fmt::format("unknown backend (built: {}, or all)", fmt::join(built, ", ")));
  return {option};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Seeded batch evaluation of the biped's skills: success tables per family and engine.",
               "soccerbiped-eval");
  app.require_subcommand(1);
  std::string families_list;
  for (const FamilyDef& f : families()) families_list += "\n  " + f.name + ": " + f.summary;

  CLI::App* run = app.add_subcommand("run", "run N trials of a family; families:" + families_list);
  std::string family, backend = "ode", ranges_path, out_path, shard_text = "0/1";
  int trials = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::uint64_t seed = 0;
  double duration = 0.0;
  run->add_option("--family", family, "scenario family")->required();
  run->add_option("--trials", trials, "trials per engine (push-bisect: that many evenly spaced directions)")
      ->required();
  run->add_option("--backend", backend, "engine: " + fmt::format("{}", fmt::join(builtin_backends().names(), "|")) +
                                            "|all")->capture_default_str();
  run->add_option("--jobs", jobs, "parallel trials (default: the hardware threads)")->capture_default_str();
  run->add_option("--seed", seed, "base seed; trial i's generator derives from (seed, family, i)")
      ->capture_default_str();
  run->add_option("--ranges", ranges_path, "randomisation ranges (JSON; default: the built-in ranges.json)");
  run->add_option("--out", out_path, "write every trial's record as JSON lines to FILE");
  run->add_option("--shard", shard_text, "i/n: run only the trials with index % n == i")->capture_default_str();
  run->add_option("--duration", duration, "simulated time of each run [s] (default: the ranges file's)");

  CLI::App* merge = app.add_subcommand("merge", "combine the JSON lines of shards (or runs) into one table");
  std::vector<std::string> inputs;
  std::string merge_out;
  merge->add_option("files", inputs, "JSON-lines files written by run --out")->required();
  merge->add_option("--out", merge_out, "write the merged, sorted JSON lines to FILE");

  return examples::guarded_main(app, argc, argv, [&]() -> int {
    const std::vector<std::string> order = builtin_backends().names();
    if (*run) {
      BatchPlan plan;
      plan.family = &find_family(family);
      if (trials <= 0) throw DataError("--trials", "", fmt::format("must be > 0, got {}", trials));
      if (jobs <= 0) throw DataError("--jobs", "", fmt::format("must be > 0, got {}", jobs));
      plan.backends = engines_of(backend);
      plan.shard = parse_shard(shard_text);
      RunSettings settings;
      if (run->count("--duration")) settings.duration = require_positive(duration, "--duration");
      const RangesFile ranges = ranges_path.empty() ? RangesFile::builtin() : RangesFile::load(ranges_path);
      std::vector<std::string> known;
      for (const FamilyDef& f : families()) known.push_back(f.name);
      ranges.allow_only_families(known);
      plan.trial = plan.family->configure(ranges.section(plan.family->name), settings);
      plan.trials = trials;
      plan.base_seed = seed;
      plan.jobs = jobs;
      std::ofstream out;
      if (!out_path.empty()) out = open_output(out_path);

      const int total = static_cast<int>(batch_jobs(plan).size());
      if (total == 0) std::fprintf(stderr, "soccerbiped-eval: shard %s holds none of the %d trials\n", shard_text.c_str(), trials);
      ProgressBar bar(plan.family->name, total);
      const auto start = std::chrono::steady_clock::now();
      const std::vector<TrialRecord> records = run_batch(
          plan, builtin_backends(),
          [&](const TrialRecord& r) {
            if (out.is_open()) out << to_json_line(r) << "\n" << std::flush;
          },
          [&](int done, int) { bar.update(done); });
      bar.finish();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "soccerbiped-eval: %d trials in %.1f s wall on %d jobs (%.3f trials/s), peak RSS %.0f MiB\n",
                   total, wall, std::min(jobs, std::max(total, 1)), wall > 0 ? total / wall : 0.0, peak_rss_mib());
      std::printf("%s", summary_tables(records).c_str());
      return 0;
    }

    // merge: every record once, runs not mixed, then the same order and tables as run.
    std::vector<TrialRecord> records;
    std::map<std::tuple<std::string, std::string, int>, std::string> seen;  // -> file
    std::map<std::string, std::pair<std::uint64_t, int>> run_of_family;     // -> (base seed, trials)
    for (const std::string& path : inputs) {
      for (TrialRecord& r : read_records(path)) {
        const auto key = std::make_tuple(r.family, r.backend, r.trial);
        if (seen.count(key))
          throw DataError(path, "", fmt::format("trial {} of {} on {} is also in {}", r.trial, r.family, r.backend,
                                                seen[key]));
        seen[key] = path;
        find_family(r.family);
        const auto run_id = std::make_pair(r.base_seed, r.trials);
        const auto [it, fresh] = run_of_family.emplace(r.family, run_id);
        if (!fresh && it->second != run_id)
          throw DataError(path, "", fmt::format("{} trials of seed {} of {} do not belong with those of seed {} of {}",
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
    sort_records(&records, order);
    if (!merge_out.empty()) {
      std::ofstream out = open_output(merge_out);
      for (const TrialRecord& r : records) out << to_json_line(r) << "\n";
    }
    std::printf("%s", summary_tables(records).c_str());
    return 0;
  });
}
