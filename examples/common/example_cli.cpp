#include "example_cli.hpp"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "soccerbiped/character_loader.hpp"
#include "soccerbiped/cli_values.hpp"
#include "soccerbiped/data_error.hpp"
#include "soccerbiped/run_plot.hpp"
#include "soccerbiped/walk_controller_loader.hpp"
#include "soccerbiped_builtin_backends.hpp"

namespace soccerbiped::examples {

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--backend", o.backend, "physics engine: " + fmt::format("{}", fmt::join(builtin_backends().names(), "|")))
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time [s]")->capture_default_str();
  app.add_option("--dt", o.dt, "physics and control time step [s]")->capture_default_str();
  app.add_option("--seed", o.seed, "seed for any randomness")->capture_default_str();
  app.add_option("--push", o.pushes, "T,FX,FY,FZ,DUR: force on the torso [N], world frame, from T for DUR [s]; repeatable");
  app.add_option("--contact", o.contact, "foot-ground contact: engine|penalty")->capture_default_str();
  app.add_option("--character", o.character_file, "character file (default: the built-in biped90)");
  app.add_option("--controller", o.controller_file, "controller file (default: the built-in walk)");
  app.add_option("--report", o.report, "write the JSON report to FILE, or - for standard output");
  app.add_option("--trace", o.trace, "write a CSV trace (200 Hz) to FILE");
  app.add_option("--svg", o.svg, "write a top-down SVG plot of the run to FILE");
}

void apply_common_options(const CommonOptions& o, WalkScenario* s) {
  if (!builtin_backends().contains(o.backend))
    throw DataError("--backend", o.backend,
                    fmt::format("unknown backend (built: {})", fmt::join(builtin_backends().names(), ", ")));
  s->backend = o.backend;
  s->duration = require_positive(o.duration, "--duration");
  s->dt = require_positive(o.dt, "--dt");
  if (s->dt > 0.01) throw DataError("--dt", "", fmt::format("{} s is too coarse for this character; use <= 0.01", s->dt));
  s->seed = o.seed;
  for (const std::string& p : o.pushes) {
    const std::vector<double> v = parse_number_list(p, 5, "--push");
    if (v[0] < 0) throw DataError("--push", p, "start time must be >= 0");
    if (!(v[4] > 0)) throw DataError("--push", p, "duration must be > 0");
    s->pushes.push_back({v[0], v[4], Eigen::Vector3d(v[1], v[2], v[3])});
  }
  if (o.contact == "penalty")
    throw DataError("--contact", o.contact, "the penalty contact model is not implemented yet; use engine");
  if (o.contact != "engine")
    throw DataError("--contact", o.contact, "unknown contact model (expected engine or penalty)");
  if (!o.character_file.empty()) s->character = load_character_file(o.character_file);
  const CharacterModel& model = s->character.bodies.empty() ? default_character() : s->character;
  if (!o.controller_file.empty()) s->controller = load_walk_controller_file(o.controller_file, model);
  s->trace_path = o.trace;
  if (!o.svg.empty()) {
    std::ofstream probe(o.svg, std::ios::app);
    if (!probe) throw DataError("--svg", o.svg, "cannot open file for writing");
  }
  if (!o.report.empty() && o.report != "-") {
    std::ofstream probe(o.report, std::ios::app);
    if (!probe) throw DataError("--report", o.report, "cannot open file for writing");
  }
}

int finish(const CommonOptions& o, const ScenarioReport& r) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!o.svg.empty()) write_run_plot(r, o.svg);
  const std::string json = report_to_json(r);
  if (o.report == "-") {
    std::printf("%s\n", json.c_str());
  } else if (!o.report.empty()) {
    std::ofstream out(o.report);
    out << json << "\n";
  }
  std::fprintf(stderr, "%s on %s: %.1f s simulated in %.1f s (%.1fx real time), %d steps, %.2f m at %.2f m/s: %s%s\n",
               r.scenario.c_str(), r.backend.c_str(), r.sim_time, r.wall_time, r.real_time_factor, r.steps_taken,
               r.distance, r.mean_speed, r.success ? "success" : "failure",
               r.fell ? fmt::format(" (fell at {:.2f} s: {})", *r.fall_time, r.fall_reason).c_str() : "");
  return r.success ? 0 : 1;
}

}  // namespace soccerbiped::examples
