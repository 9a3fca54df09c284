#include "soccerbiped/sim/scenario_run.hpp"
#include "pushed_walk.hpp"

#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/sim/report_json.hpp"

namespace soccerbiped::eval {

PushedWalkRun run_pushed_walk(const PushedWalk& w, const BackendRegistry& backends) {
  Scenario s;
  s.name = w.name;
  s.backend = w.backend;
  s.duration = w.duration;
  s.seed = w.seed;
  s.speed = w.speed;
  const Eigen::Vector3d force_W(w.force * std::cos(w.direction), w.force * std::sin(w.direction), 0.0);
  if (w.force > 0) s.pushes.push_back({w.push_start, w.push_duration, force_W});
  s.blow_up_is_error = false;  // a blown-up trial is recorded as a failure; the batch goes on
  if (w.overrides) w.overrides->apply(&s);
  PushedWalkRun run{run_scenario(s, backends), ""};
  // fmt's "{}" prints the shortest text that reads back as the same double.
  run.replay = fmt::format("soccerbiped-walk --backend {} --duration {} --seed {}", w.backend, w.duration, w.seed);
  if (w.speed) run.replay += fmt::format(" --speed {}", *w.speed);
  if (w.overrides) run.replay += w.overrides->replay_options(ReplayProgram::kWalk);
  if (w.force > 0)
    run.replay += fmt::format(" --push {},{},{},0,{}", w.push_start, force_W.x(), force_W.y(), w.push_duration);
  return run;
}

void show_run(const PushedWalkRun& run, TrialResult* out) {
  out->sim_time = run.report.sim_time;
  out->wall_time = run.report.wall_time;
  out->report_json = report_to_json(run.report);
  out->non_finite = non_finite_numbers(run.report);
  out->replay = run.replay;
}

}  // namespace soccerbiped::eval
