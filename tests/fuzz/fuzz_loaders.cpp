// soccerbiped_fuzz_loaders: feeds every loader of the library (and the
// viewer's trace reader) mutated copies of the shipped files and demands that each input be either accepted or
// refused with a DataError: any other exception fails, and under ASan + UBSan
// so does any memory error or undefined behaviour (the input is then saved
// first, to become part of the regression corpus).
//
//   soccerbiped_fuzz_loaders --inputs 20000 --seed 1 --corpus tests/fuzz/corpus --save /tmp/crashes
//
// The corpus (files "<target>--<name>.json") is replayed before the random
// inputs. Exit status: 0 no failure, 1 a failure, 2 bad options.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#if defined(__SANITIZE_ADDRESS__) && __has_include(<sanitizer/common_interface_defs.h>)
#include <sanitizer/common_interface_defs.h>
#define SB_FUZZ_DEATH_CALLBACK 1
#endif

#ifdef SB_FUZZ_TRACE
#include "trace_replay.hpp"
#endif
#include "families.hpp"
#include "json_mutator.hpp"
#include "ranges.hpp"
#include "soccerbiped/control/feedback_error_learning.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/trace_writer.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "recording_world.hpp"
#include "state_builder.hpp"
#include "trial_record.hpp"

namespace soccerbiped {
extern const char* const kEvalRangesJson;  // the eval's built-in ranges.json
}

namespace {

using namespace soccerbiped;
namespace fs = std::filesystem;

constexpr double kDt = 0.0005;     // [s]
constexpr int kControlTicks = 40;  // of an accepted walk: the controller on a standing state

// A loader under test: shipped texts to mutate and what loading one means.
struct Target {
  std::string name;
  std::vector<std::string> seeds;
  std::function<void(const std::string& text)> load;
};

// An accepted walk is also bound to its character and run for a few ticks:
// values a loader lets through must not make the controller misbehave.
void run_walk(const CharacterModel& model, const WalkControllerDef& def) {
  const WalkController walk(model, def, kDt);
  WalkMemory memory = walk.initial_memory();
  const CharacterState state = testing::StateBuilder(model).foot_force(Side::kLeft, 450).foot_force(Side::kRight, 450).build();
  std::vector<Eigen::Vector3d> tau_W(model.joints.size(), Eigen::Vector3d::Zero());
  const WalkCommand command;
  for (int i = 0; i < kControlTicks; ++i) walk.compute(state, command, memory, tau_W.data());
}

// An accepted character's penalty contact on a standing state, sunk 2 mm:
// the law's forces must stay finite whatever points and parameters got through.
void run_penalty_ground(const CharacterModel& model) {
  if (!model.has_contact_points()) return;
  testing::RecordingWorld world;
  const CharacterId id = world.add_character(model, model.default_pose);
  PenaltyGround ground(&world, id, model);
  CharacterState state = testing::StateBuilder(model).shift({0.0, 0.0, -0.002}).build();
  for (int i = 0; i < kControlTicks; ++i) {
    ground.apply(state);
    ground.report_into(&state);
  }
  for (const PenaltyPoint& p : ground.points())
    if (!p.f_W.allFinite()) throw std::logic_error("penalty ground: a non-finite force from an accepted character");
  penalty_stability_warnings(model, kDt);
}

std::string fel_seed() {
  FeedbackErrorLearner fel(4, 20, 0.5);
  for (int i = 0; i < 200; ++i) fel.observe(i % 4, (i % 50) / 50.0, Eigen::Vector3d(0.1 * i, -0.2, 3.0));
  fel.flush();
  return fel.to_json();
}

std::string record_seed() {
  eval::TrialRecord r;
  r.family = "kick";
  r.backend = "ode";
  r.trials = 3;
  r.trial = 1;
  r.metrics = {{"ball_speed", 7.5}, {"goal_time", std::nullopt}};
  r.report = {{"schema", "soccerbiped.report/1"}, {"simulation_error", nullptr}};
  r.non_finite = {"/ball/max_speed"};
  return eval::to_json_line(r);
}

// A --trace CSV of a standing biped (no engine here), read back as text.
std::string trace_seed(const fs::path& path) {
  const CharacterModel& model = default_character();
  const WalkController walk(model, default_walk_controller(model), kDt);
  {
    TraceWriter trace(path.string(), model, walk.legs());
    GaitStatus gait;
    for (int i = 0; i < 30; ++i) {
      const CharacterState state = testing::StateBuilder(model).time(0.005 * i).shift({0.01 * i, 0, 0}).build();
      gait.phase = i / 30.0;
      trace.write(0.005 * i, state, gait, nullptr, nullptr);
    }
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Where the trace target writes each input for read_trace, which takes a path.
fs::path scratch_trace() {
  return fs::temp_directory_path() / ("sb-fuzz-trace-" + std::to_string(::getpid()) + ".csv");
}

std::vector<Target> targets() {
  const CharacterModel& biped = default_character();
  const CharacterModel& human_feet = human_feet_character();
  std::vector<Target> out;
  out.push_back({"character", {default_character_json(), human_feet_character_json()}, [](const std::string& text) {
                   const CharacterModel model = parse_character(text, "fuzz-character.json");
                   run_walk(model, parse_walk_controller(default_walk_controller_json(), "walk.json", model));
                   run_penalty_ground(model);
                 }});
  out.push_back({"walk", {default_walk_controller_json(), four_state_walk_controller_json()},
                 [&biped](const std::string& text) { run_walk(biped, parse_walk_controller(text, "fuzz-walk.json", biped)); }});
  out.push_back({"walk-capture-point", {capture_point_walk_controller_json()}, [&human_feet](const std::string& text) {
                   run_walk(human_feet, parse_walk_controller(text, "fuzz-walk.json", human_feet));
                 }});
  out.push_back({"skill", {default_dribble_controller_json(), default_kick_controller_json()},
                 [](const std::string& text) { parse_soccer_controller(text, "fuzz-skill.json"); }});
  out.push_back({"ranges", {kEvalRangesJson}, [](const std::string& text) {
                   const eval::RangesFile ranges = eval::RangesFile::parse(text, "fuzz-ranges.json");
                   std::vector<std::string> names;
                   for (const eval::FamilyDef& f : eval::families()) names.push_back(f.name);
                   ranges.allow_only_families(names);
                   for (const eval::FamilyDef& f : eval::families()) f.configure(ranges.section(f.name), {});
                 }});
  out.push_back({"fel", {fel_seed()}, [](const std::string& text) {
                   FeedbackErrorLearner fel(4, 20, 0.5);
                   fel.load_json(text, "fuzz-fel.json");
                 }});
  out.push_back({"trial-record", {record_seed()},
                 [](const std::string& text) { eval::record_from_json_line(text, "fuzz.jsonl:1"); }});
#ifdef SB_FUZZ_TRACE
  out.push_back({"trace", {trace_seed(scratch_trace())}, [](const std::string& text) {
                   const fs::path path = scratch_trace();
                   std::ofstream(path, std::ios::binary) << text;
                   const viewer::Trace trace = viewer::read_trace(path.string());
                   trace.at(trace.end_time() / 2);
                 }});
#endif
  return out;
}

// The input in flight, for the sanitizers' death callback.
std::string g_save_dir, g_current_target, g_current_input;
// Accepted inputs kept for the programs to run (tests/cli/run_accepted.py).
std::string g_keep_dir;
long g_keep_per_target = 0;
std::map<std::string, long> g_kept;

std::string save_input(const std::string& target, const std::string& text, const std::string& tag) {
  if (g_save_dir.empty()) return "";
  fs::create_directories(g_save_dir);
  const std::string path = g_save_dir + "/" + target + "--" + tag + ".json";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

#ifdef SB_FUZZ_DEATH_CALLBACK
void on_sanitizer_death() {
  const std::string path = save_input(g_current_target, g_current_input, "sanitizer-crash");
  std::fprintf(stderr, "soccerbiped_fuzz_loaders: the sanitizer stopped on a %s input%s%s\n",
               g_current_target.c_str(), path.empty() ? "" : ", saved to ", path.c_str());
}
#endif

struct Tally {
  long accepted = 0, refused = 0, failed = 0;
};

// One input: accepted, refused with a DataError, or a failure (kept).
void try_input(const Target& t, const std::string& text, const std::string& tag, Tally* tally) {
  g_current_target = t.name;
  g_current_input = text;
  try {
    t.load(text);
    ++tally->accepted;
    if (!g_keep_dir.empty() && g_kept[t.name] < g_keep_per_target) {
      fs::create_directories(g_keep_dir);
      std::ofstream(g_keep_dir + "/" + t.name + "--" + tag + ".json", std::ios::binary) << text;
      ++g_kept[t.name];
    }
  } catch (const DataError&) {
    ++tally->refused;
  } catch (const std::exception& e) {
    ++tally->failed;
    const std::string path = save_input(t.name, text, tag);
    std::fprintf(stderr, "FAIL %s input %s: not a DataError: %s%s%s\n", t.name.c_str(), tag.c_str(), e.what(),
                 path.empty() ? "" : "; saved to ", path.c_str());
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Fuzz every loader with mutated shipped files (see the header of fuzz_loaders.cpp).",
               "soccerbiped_fuzz_loaders");
  long inputs = 20000;
  std::uint64_t seed = 1;
  std::string corpus;
  app.add_option("--inputs", inputs, "random inputs to try")->capture_default_str()->check(CLI::Range(0L, 100000000L));
  app.add_option("--seed", seed, "seed of the mutations")->capture_default_str();
  app.add_option("--corpus", corpus, "directory of inputs to replay first (<target>--<name>.json)");
  app.add_option("--save", g_save_dir, "directory to save failing inputs in");
  std::string seeds_dir;
  app.add_option("--write-seeds", seeds_dir, "write every target's unmutated inputs to this directory and stop");
  app.add_option("--keep-accepted", g_keep_dir, "save accepted inputs (<target>--<tag>.json) in this directory");
  app.add_option("--keep-per-target", g_keep_per_target, "how many accepted inputs of each target to save")
      ->capture_default_str();
  bool inject_failure = false;
  app.add_flag("--inject-failure", inject_failure, "also feed a loader that throws std::logic_error (checks the harness)");
  CLI11_PARSE(app, argc, argv);
#ifdef SB_FUZZ_DEATH_CALLBACK
  __sanitizer_set_death_callback(on_sanitizer_death);
#endif

  const std::vector<Target> all = targets();
  if (!seeds_dir.empty()) {
    g_save_dir = seeds_dir;
    for (const Target& t : all)
      for (std::size_t i = 0; i < t.seeds.size(); ++i) save_input(t.name, t.seeds[i], "seed" + std::to_string(i));
    return 0;
  }
  std::map<std::string, Tally> tallies;
  const auto start = std::chrono::steady_clock::now();
  long replayed = 0;
  if (!corpus.empty()) {
    if (!fs::is_directory(corpus)) {
      std::fprintf(stderr, "soccerbiped_fuzz_loaders: --corpus: %s: not a directory\n", corpus.c_str());
      return 2;
    }
    for (const auto& entry : fs::directory_iterator(corpus)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".json") continue;  // the corpus's README
      const std::string target = name.substr(0, name.find("--"));
      const auto t = std::find_if(all.begin(), all.end(), [&](const Target& x) { return x.name == target; });
      if (t == all.end()) {
        std::fprintf(stderr, "soccerbiped_fuzz_loaders: %s: no target '%s'\n", name.c_str(), target.c_str());
        return 2;
      }
      try_input(*t, read_file(entry.path()), "corpus-" + name, &tallies[t->name]);
      ++replayed;
    }
  }
  if (inject_failure) {
    const Target broken{"self-test", {"{}"}, [](const std::string&) { throw std::logic_error("injected failure"); }};
    try_input(broken, "{}", "injected", &tallies[broken.name]);
  }
  fuzz::JsonMutator mutator(seed);
  std::mt19937_64 pick(seed ^ 0x9e3779b97f4a7c15ULL);
  for (long i = 0; i < inputs; ++i) {
    const Target& t = all[pick() % all.size()];
    const std::string& base = t.seeds[pick() % t.seeds.size()];
    try_input(t, mutator.mutate(base), "seed" + std::to_string(seed) + "-" + std::to_string(i), &tallies[t.name]);
  }

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long failed = 0;
  for (const auto& [name, t] : tallies) {
    std::printf("%-20s accepted %6ld  refused %6ld  failed %ld\n", name.c_str(), t.accepted, t.refused, t.failed);
    failed += t.failed;
  }
  std::printf("%ld corpus inputs and %ld random inputs (seed %llu) in %.1f s: %ld failed\n", replayed, inputs,
              static_cast<unsigned long long>(seed), wall, failed);
  return failed == 0 ? 0 : 1;
}
