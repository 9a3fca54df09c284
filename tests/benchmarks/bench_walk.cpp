// Walk benchmarks (Google Benchmark; built, not run as tests):
//   peak RSS of one 20 s walk scenario per engine,
//   real-time factor of a 60 s walk per engine,
//   walk controller compute per control tick (SIMBICON and the footstep walk),
//   engine step time with zero torques vs with the walk controller (either), and the
//   two interleaved on the same walk as the library's overhead ratio, and
//   the walk's step with the engine's foot contact vs the penalty model (and
//   the penalty model's own share of it).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>

#include <benchmark/benchmark.h>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/sim/fall_detector.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/sim/report.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "soccerbiped_builtin_backends.hpp"

using namespace soccerbiped;

namespace {

constexpr double kDt = 1.0 / 2000.0;

std::string backend_arg(const benchmark::State& state) {
  return builtin_backends().names().at(static_cast<std::size_t>(state.range(0)));
}

// Which walk a benchmark runs: the seed's SIMBICON walk on the default
// character, or the footstep walk (capture-point balance) on the human-feet one.
enum class Walk { kSimbicon, kFootstep };

const CharacterModel& character_of(Walk walk) {
  return walk == Walk::kFootstep ? human_feet_character() : default_character();
}

WalkControllerDef controller_of(Walk walk) {
  return walk == Walk::kFootstep ? capture_point_walk_controller(human_feet_character())
                                 : default_walk_controller(default_character());
}

// A world with the biped walking for `warmup` seconds, the controller and state.
struct Walking {
  const CharacterModel& model;
  std::unique_ptr<World> world;
  CharacterId id;
  WalkController controller;
  WalkMemory memory;
  CharacterState state;
  std::vector<Eigen::Vector3d> tau;
  WalkCommand command;
  std::optional<PenaltyGround> ground;  // with --contact penalty

  Walking(const std::string& backend, double warmup, Walk walk = Walk::kSimbicon,
          ContactModel contact = ContactModel::kEngine)
      : model(character_of(walk)),
        world(builtin_backends().create(backend)),
        controller(model, controller_of(walk), kDt),
        memory(controller.initial_memory()),
        tau(model.joints.size()) {
    CharacterPose pose = model.default_pose;
    pose.v_W = Eigen::Vector3d(0.4, 0.25, 0);
    id = world->add_character(model, pose);
    if (contact == ContactModel::kPenalty) ground.emplace(world.get(), id, model);
    command.speed = 0.9;
    world->read_character_state(id, &state);
    for (int i = 0; i < static_cast<int>(warmup / kDt); ++i) tick(true);
  }
  void tick(bool control) {
    if (control) {
      controller.compute(state, command, memory, tau.data());
      world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    }
    if (ground) ground->apply(state);
    world->step(kDt);
    world->read_character_state(id, &state);
    if (ground) ground->report_into(&state);
  }
};

// Peak resident set [KiB] of a child process forked here that runs `body`.
template <typename Body>
long child_peak_rss_kib(Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    _exit(0);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss;
}

// A fresh process per measurement, so earlier benchmarks do not raise the
// peak; a child that only exits gives the baseline the scenario adds to.
void BM_ScenarioPeakRss(benchmark::State& state) {
  const std::string backend = backend_arg(state);
  long peak = 0, baseline = 0;
  for (auto _ : state) {
    baseline = child_peak_rss_kib([] {});
    peak = child_peak_rss_kib([&] {
      Scenario s;
      s.backend = backend;
      s.duration = 20.0;
      if (run_scenario(s, builtin_backends()).fell) std::exit(1);
    });
  }
  if (peak < 0 || baseline < 0) state.SkipWithError("the scenario's child process failed");
  state.counters["peak_rss_MiB"] = peak / 1024.0;
  state.counters["baseline_rss_MiB"] = baseline / 1024.0;
  state.counters["scenario_rss_MiB"] = (peak - baseline) / 1024.0;
  state.SetLabel(backend);
}

void BM_WalkRealTimeFactor(benchmark::State& state) {
  const std::string backend = backend_arg(state);
  double rtf = 0;
  for (auto _ : state) {
    Scenario s;
    s.backend = backend;
    s.duration = 60.0;
    const ScenarioReport r = run_scenario(s, builtin_backends());
    rtf = r.real_time_factor;
    benchmark::DoNotOptimize(r.distance);
  }
  state.counters["real_time_factor"] = rtf;
  state.SetLabel(backend);
}

// range(0): the walk (0 SIMBICON, 1 the footstep walk).
void BM_ControllerTick(benchmark::State& state) {
  const Walk walk = static_cast<Walk>(state.range(0));
  Walking w(builtin_backends().names().front(), 2.0, walk);
  for (auto _ : state) {
    w.controller.compute(w.state, w.command, w.memory, w.tau.data());
    benchmark::DoNotOptimize(w.tau.data());
  }
  state.SetLabel(walk == Walk::kFootstep ? "footstep walk" : "simbicon");
}

// range(0): the backend, range(1): the walk.
void BM_StepWithController(benchmark::State& state) {
  const Walk walk = static_cast<Walk>(state.range(1));
  Walking w(backend_arg(state), 2.0, walk);
  for (auto _ : state) w.tick(true);
  state.SetLabel(backend_arg(state) + (walk == Walk::kFootstep ? ", footstep walk" : ", simbicon"));
}

void BM_StepZeroTorque(benchmark::State& state) {
  // Same state, no torques: the biped sags, so restart it every 0.1 s.
  const std::string backend = backend_arg(state);
  auto w = std::make_unique<Walking>(backend, 2.0);
  int n = 0;
  for (auto _ : state) {
    w->tick(false);
    if (++n == 200) {
      state.PauseTiming();
      w = std::make_unique<Walking>(backend, 2.0);
      n = 0;
      state.ResumeTiming();
    }
  }
  state.SetLabel(backend);
}

// Step time with and without the controller on the same walk: every block
// of 40 controlled ticks is followed by 4 with zero torques (2 ms, too short
// to upset the gait), so both see the same states and contacts.
void BM_OverheadRatio(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const std::string backend = backend_arg(state);
  auto w = std::make_unique<Walking>(backend, 2.0);
  double with_s = 0, zero_s = 0;
  long with_n = 0, zero_n = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int i = 0; i < 40; ++i) w->tick(true);
    const auto t1 = Clock::now();
    for (int i = 0; i < 4; ++i) w->tick(false);
    const auto t2 = Clock::now();
    with_s += std::chrono::duration<double>(t1 - t0).count();
    zero_s += std::chrono::duration<double>(t2 - t1).count();
    with_n += 40;
    zero_n += 4;
    if (check_fall(default_character(), w->state).fell) {
      state.PauseTiming();
      w = std::make_unique<Walking>(backend, 2.0);
      state.ResumeTiming();
    }
  }
  const double with_us = 1e6 * with_s / static_cast<double>(with_n);
  const double zero_us = 1e6 * zero_s / static_cast<double>(zero_n);
  state.counters["step_with_controller_us"] = with_us;
  state.counters["step_zero_torque_us"] = zero_us;
  state.counters["overhead_ratio"] = with_us / zero_us;
  state.SetLabel(backend);
}

// range(0): the backend, range(1): the foot contact (0 engine, 1 penalty).
// A whole control tick of the SIMBICON walk: controller, contact, step, read.
void BM_StepByContact(benchmark::State& state) {
  const auto contact = static_cast<ContactModel>(state.range(1));
  auto w = std::make_unique<Walking>(backend_arg(state), 2.0, Walk::kSimbicon, contact);
  for (auto _ : state) {
    w->tick(true);
    if (check_fall(default_character(), w->state).fell) {
      state.PauseTiming();
      w = std::make_unique<Walking>(backend_arg(state), 2.0, Walk::kSimbicon, contact);
      state.ResumeTiming();
    }
  }
  state.SetLabel(backend_arg(state) + ", " + contact_model_name(contact) + " contact");
}

// The penalty model alone: the ten points' law, forces handed to the world,
// and the snapshot's contact filled in, on a walking state.
void BM_PenaltyGroundTick(benchmark::State& state) {
  Walking w(backend_arg(state), 2.0, Walk::kSimbicon, ContactModel::kPenalty);
  for (auto _ : state) {
    w.ground->apply(w.state);
    w.ground->report_into(&w.state);
    benchmark::DoNotOptimize(w.state.foot_grf_W.data());
  }
  state.SetLabel(backend_arg(state));
}

void backends_and_contacts(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < builtin_backends().names().size(); ++i)
    for (int contact : {0, 1}) b->Args({static_cast<int>(i), contact});
}

void backends_args(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < builtin_backends().names().size(); ++i) b->Arg(static_cast<int>(i));
}

void backends_and_walks(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < builtin_backends().names().size(); ++i)
    for (int walk : {0, 1}) b->Args({static_cast<int>(i), walk});
}

}  // namespace

BENCHMARK(BM_ScenarioPeakRss)->Apply(backends_args)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_WalkRealTimeFactor)->Apply(backends_args)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_ControllerTick)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepWithController)->Apply(backends_and_walks)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepZeroTorque)->Apply(backends_args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OverheadRatio)->Apply(backends_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepByContact)->Apply(backends_and_contacts)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PenaltyGroundTick)->Apply(backends_args)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
