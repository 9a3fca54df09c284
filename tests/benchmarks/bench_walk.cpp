// Walk benchmarks (Google Benchmark; built, not run as tests):
//   real-time factor of a 60 s walk per engine,
//   walk controller compute per control tick,
//   engine step time with zero torques vs with the walk controller.

#include <benchmark/benchmark.h>

#include "soccerbiped/character_loader.hpp"
#include "soccerbiped/walk_controller.hpp"
#include "soccerbiped/walk_controller_loader.hpp"
#include "soccerbiped/walk_scenario.hpp"
#include "soccerbiped_builtin_backends.hpp"

using namespace soccerbiped;

namespace {

constexpr double kDt = 1.0 / 2000.0;

std::string backend_arg(const benchmark::State& state) {
  return builtin_backends().names().at(static_cast<std::size_t>(state.range(0)));
}

// A world with the biped walking for `warmup` seconds, the controller and state.
struct Walking {
  std::unique_ptr<World> world;
  CharacterId id;
  WalkController controller;
  CharacterState state;
  std::vector<Eigen::Vector3d> tau;
  WalkCommand command;

  Walking(const std::string& backend, double warmup)
      : world(builtin_backends().create(backend)),
        controller(default_character(), default_walk_controller(default_character()), kDt),
        tau(default_character().joints.size()) {
    CharacterPose pose = default_character().default_pose;
    pose.v_W = Eigen::Vector3d(0.4, 0.25, 0);
    id = world->add_character(default_character(), pose);
    command.speed = 0.9;
    world->read_character_state(id, &state);
    for (int i = 0; i < static_cast<int>(warmup / kDt); ++i) tick(true);
  }
  void tick(bool control) {
    if (control) {
      controller.compute(state, command, tau.data());
      world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    }
    world->step(kDt);
    world->read_character_state(id, &state);
  }
};

void BM_WalkRealTimeFactor(benchmark::State& state) {
  const std::string backend = backend_arg(state);
  double rtf = 0;
  for (auto _ : state) {
    WalkScenario s;
    s.backend = backend;
    s.duration = 60.0;
    const ScenarioReport r = run_walk_scenario(s, builtin_backends());
    rtf = r.real_time_factor;
    benchmark::DoNotOptimize(r.distance);
  }
  state.counters["real_time_factor"] = rtf;
  state.SetLabel(backend);
}

void BM_ControllerTick(benchmark::State& state) {
  Walking w(builtin_backends().names().front(), 2.0);
  for (auto _ : state) {
    w.controller.compute(w.state, w.command, w.tau.data());
    benchmark::DoNotOptimize(w.tau.data());
  }
}

void BM_StepWithController(benchmark::State& state) {
  Walking w(backend_arg(state), 2.0);
  for (auto _ : state) w.tick(true);
  state.SetLabel(backend_arg(state));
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

void backends_args(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < builtin_backends().names().size(); ++i) b->Arg(static_cast<int>(i));
}

}  // namespace

BENCHMARK(BM_WalkRealTimeFactor)->Apply(backends_args)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_ControllerTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepWithController)->Apply(backends_args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepZeroTorque)->Apply(backends_args)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
