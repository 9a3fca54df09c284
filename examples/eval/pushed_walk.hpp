#pragma once
// The run the walk families are made of: the default walk, at its own or a
// commanded speed, with one torso push or none, exactly as `soccerbiped-walk
// --speed V --push T,FX,FY,0,DUR` runs it, so every trial can be replayed
// with the walk program.

#include <cstdint>
#include <optional>
#include <string>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report.hpp"
#include "family.hpp"
#include "run_overrides.hpp"

namespace soccerbiped::eval {

struct PushedWalk {
  std::string name;               ///< scenario name in the report
  std::string backend;
  double duration = 0.0;          ///< simulated time [s]
  std::uint32_t seed = 0;
  double push_start = 0.0;        ///< [s]
  double push_duration = 0.2;     ///< [s]
  double force = 0.0;             ///< [N], horizontal
  double direction = 0.0;         ///< [rad] about z from +x (the walking direction)
  std::optional<double> speed;    ///< commanded walking speed [m/s]; default: the walk file's
  const RunOverrides* overrides = nullptr;  ///< the batch's (--balance, --contact, --dt, walk file); may be null
};

struct PushedWalkRun {
  ScenarioReport report;
  std::string replay;             ///< the soccerbiped-walk command line of this run
};

PushedWalkRun run_pushed_walk(const PushedWalk& walk, const BackendRegistry& backends);

/// The part of a trial every walk family fills alike from the run it shows:
/// its times, its report and that report's non-finite numbers, its replay.
void show_run(const PushedWalkRun& run, TrialResult* out);

}  // namespace soccerbiped::eval
