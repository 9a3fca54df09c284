#include "example_cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped_programs/balance_choice.hpp"
#include "soccerbiped_programs/cli_values.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped_programs/run_plot.hpp"
#include "soccerbiped/sim/report_json.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"

namespace soccerbiped::examples {

void add_common_options(CLI::App& app, CommonOptions& o, const BackendRegistry& backends) {
  app.add_option("--backend", o.backend, "physics engine: " + fmt::format("{}", fmt::join(backends.names(), "|")))
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time [s]")->capture_default_str();
  app.add_option("--dt", o.dt, "physics and control time step [s]")->capture_default_str();
  app.add_option("--seed", o.seed, "seed for any randomness")->capture_default_str();
  app.add_option("--push", o.pushes, "T,FX,FY,FZ,DUR: force on the torso [N], world frame, from T for DUR [s]; repeatable");
  app.add_option("--contact", o.contact, "foot-ground contact: engine|penalty")->capture_default_str();
  app.add_option("--balance", o.balance,
                 "balance strategy: simbicon|capture-point (default: the walk controller file's; capture-point "
                 "alone means the built-in footstep walk on the human-feet character)");
  app.add_option("--character", o.character_file,
                 "character file (default: the built-in biped90; with --balance capture-point biped90_human_feet)");
  app.add_option("--controller", o.controller_file, "controller file (walk: the walk; dribble, kick: the skill; default built in)");
  app.add_option("--report", o.report, "write the JSON report to FILE, or - for standard output");
  app.add_option("--trace", o.trace, "write a CSV trace (200 Hz) to FILE");
  app.add_option("--svg", o.svg, "write a top-down SVG plot of the run to FILE");
  app.add_option("--solver", o.solver,
                 "contact solver: exact (ODE's direct dWorldStep) or iterative (ODE's QuickStep; cheaper, less exact; "
                 "Bullet and MuJoCo are iterative anyway)")
      ->capture_default_str();
  app.add_option("--solver-iterations", o.solver_iterations,
                 "iterations of an iterative solver (Bullet, MuJoCo, ODE's QuickStep; default 50)");
}


void apply_common_options(const CommonOptions& o, const BackendRegistry& backends, Scenario* s) {
  if (!backends.contains(o.backend))
    throw DataError("--backend", o.backend,
                    fmt::format("unknown backend (built: {})", fmt::join(backends.names(), ", ")));
  s->backend = o.backend;
  s->duration = require_positive(o.duration, "--duration");
  if (s->duration > kMaxScenarioDuration)
    throw DataError("--duration", "", fmt::format("must be <= {} s, got {}", kMaxScenarioDuration, s->duration));
  s->dt = require_positive(o.dt, "--dt");
  if (s->dt > 0.01) throw DataError("--dt", "", fmt::format("{} s is too coarse for this character; use <= 0.01", s->dt));
  // Finer steps change nothing measurable and make a run take days.
  if (s->dt < 1e-5) throw DataError("--dt", "", fmt::format("{} s is finer than any use needs; use >= 1e-05", s->dt));
  s->seed = o.seed;
  for (const std::string& p : o.pushes) {
    const std::vector<double> v = parse_number_list(p, 5, "--push");
    if (v[0] < 0) throw DataError("--push", p, "start time must be >= 0");
    if (!(v[4] > 0)) throw DataError("--push", p, "duration must be > 0");
    s->pushes.push_back({v[0], v[4], Eigen::Vector3d(v[1], v[2], v[3])});
  }
  s->contact = parse_contact_model(o.contact, "--contact");
  apply_solver_options(o.solver, o.solver_iterations, &s->world);
  if (!o.character_file.empty()) s->character = load_character_file(o.character_file);
  if (o.balance == "capture-point" && o.character_file.empty()) s->character = human_feet_character();
  const CharacterModel& model = s->character.bodies.empty() ? default_character() : s->character;
  if (!o.controller_file.empty() && s->skill == ScenarioSkill::kWalk)
    s->controller = load_walk_controller_file(o.controller_file, model);
  if (s->skill == ScenarioSkill::kWalk) apply_balance_choice(o.balance, !o.character_file.empty(), s);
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

void add_learning_options(CLI::App& app, LearningOptions& o) {
  app.add_option("--fel", o.fel, "feedback error learning: on|off (default: the controller's)");
  app.add_option("--gain-scale", o.gain_scale, "multiply every PD gain (e.g. 0.5 for low-gain control)")
      ->capture_default_str();
  app.add_option("--fel-load", o.fel_load, "start from learned feed-forward tables (JSON)");
  app.add_option("--fel-save", o.fel_save, "write the learned tables at the end (JSON)");
}

void apply_learning_options(const LearningOptions& o, Scenario* s) {
  if (o.fel == "on") s->fel = true;
  else if (o.fel == "off") s->fel = false;
  else if (!o.fel.empty()) throw DataError("--fel", o.fel, "expected on or off");
  s->gain_scale = require_positive(o.gain_scale, "--gain-scale");
  if (s->gain_scale > kMaxGainScale)
    throw DataError("--gain-scale", "", fmt::format("must be <= {}, got {}", kMaxGainScale, s->gain_scale));
  s->fel_load_path = o.fel_load;
  s->fel_save_path = o.fel_save;
}

void add_walk_options(CLI::App& app, WalkOptions& o) {
  app.add_option("--speed", o.speed, "forward speed [m/s] (default: the controller's)");
  app.add_option("--heading", o.heading, "heading to walk [rad], about z")->capture_default_str();
  app.add_option("--turn", o.turns, "T,RAD: from time T walk with heading RAD; repeatable");
  app.add_option("--speed-at", o.speeds, "T,V: from time T walk at V m/s; repeatable");
  app.add_option("--sideways-at", o.laterals, "T,V: from time T step sideways at V m/s (+ left); repeatable");
  app.add_option("--footstep", o.footsteps,
                 "X,Y[,TURN]: request the next step's ankle X forward of the stance ankle and Y toward the swing side "
                 "[m], the plan's frame turned by TURN [rad, + left]; repeatable, taken in order. With --balance "
                 "capture-point the steps land within 1-2 cm; the SIMBICON walk steers only by the step's time and a "
                 "learned hip roll (a few cm, at the walk's own width)");
  app.add_option("--footsteps-from", o.footsteps_from, "time the first requested step may start [s]")
      ->capture_default_str();
}

void apply_walk_options(const CLI::App& app, const WalkOptions& o, Scenario* s) {
  if (app.count("--speed")) s->speed = require_finite(o.speed, "--speed");
  s->command.heading = require_finite(o.heading, "--heading");
  const auto heading_in_range = [](double h, const std::string& text, const char* option) {
    if (!(std::abs(h) <= kMaxHeading))
      throw DataError(option, text, fmt::format("heading must be within ±{:.4g} rad (radians, not degrees)", kMaxHeading));
    return h;
  };
  heading_in_range(s->command.heading, fmt::format("{}", o.heading), "--heading");
  // Every "from time T" event starts at T >= 0 (the run starts at 0).
  const auto event_time = [](double time, const std::string& text, const char* option) {
    if (time < 0) throw DataError(option, text, "time must be >= 0");
    return time;
  };
  for (const std::string& t : o.turns) {
    const auto v = parse_number_list(t, 2, "--turn");
    s->headings.push_back({event_time(v[0], t, "--turn"), heading_in_range(v[1], t, "--turn")});
  }
  // X,Y or X,Y,TURN; a plan with any turn gets a turn (0 if not given) for every step.
  std::vector<double> turns;
  bool turning = false;
  for (const std::string& t : o.footsteps) {
    const bool with_turn = std::count(t.begin(), t.end(), ',') == 2;
    const auto v = parse_number_list(t, with_turn ? 3 : 2, "--footstep");
    if (!(v[0] >= kMinFootstepLength && v[0] <= kMaxFootstepLength && v[1] >= kMinFootstepWidth &&
          v[1] <= kMaxFootstepWidth))
      throw DataError("--footstep", t,
                      fmt::format("unreachable: X must be in [{}, {}] and Y in [{}, {}] m (a step a leg can take; "
                                  "a smaller Y would cross the stance foot)",
                                  kMinFootstepLength, kMaxFootstepLength, kMinFootstepWidth, kMaxFootstepWidth));
    if (with_turn && !(std::abs(v[2]) <= kMaxFootstepTurn))
      throw DataError("--footstep", t, fmt::format("TURN must be within ±{} rad per step", kMaxFootstepTurn));
    s->footstep_plan.emplace_back(v[0], v[1]);
    turns.push_back(with_turn ? v[2] : 0.0);
    turning = turning || with_turn;
  }
  if (turning) s->footstep_turns = turns;
  s->footstep_plan_start = require_finite(o.footsteps_from, "--footsteps-from");
  if (s->footstep_plan_start < 0)
    throw DataError("--footsteps-from", "", fmt::format("must be >= 0, got {}", s->footstep_plan_start));
  for (const std::string& t : o.laterals) {
    const auto v = parse_number_list(t, 2, "--sideways-at");
    if (std::abs(v[1]) > kMaxLateralSpeed)
      throw DataError("--sideways-at", t, fmt::format("speed must be in [-{0}, {0}] m/s", kMaxLateralSpeed));
    s->lateral_speeds.push_back({event_time(v[0], t, "--sideways-at"), v[1]});
  }
  for (const std::string& t : o.speeds) {
    const auto v = parse_number_list(t, 2, "--speed-at");
    if (!(v[1] >= 0 && v[1] <= kMaxWalkSpeed))
      throw DataError("--speed-at", t, fmt::format("speed must be in [0, {}] m/s", kMaxWalkSpeed));
    s->speeds.push_back({event_time(v[0], t, "--speed-at"), v[1]});
  }
}

void add_soccer_options(CLI::App& app, SoccerOptions& o, bool kick) {
  app.add_option("--ball", o.ball, "X,Y[,VX,VY]: ball released at X,Y [m], rolling at VX,VY [m/s], world frame");
  app.add_option("--goal", o.goal, "X,Y: centre of the goal mouth [m]; the mouth faces the ball");
  app.add_option("--goal-width", o.goal_width, "goal mouth width [m]")->capture_default_str();
  app.add_option("--walk-controller", o.walk_controller, "walk controller file (default: the built-in walk)");
  if (kick) {
    app.add_option("--target", o.target, "X,Y: kick toward this point on an open field (no goal) [m]");
    app.add_option("--distance", o.distance, "commanded kick distance [m] (with --target)");
  }
}

void apply_soccer_options(const CommonOptions& c, const SoccerOptions& o, ScenarioSkill skill, Scenario* s) {
  const bool kick = skill == ScenarioSkill::kKick;
  s->skill = skill;
  s->name = kick ? "kick" : "dribble";
  BallRelease ball;
  ball.p_W = kick ? Eigen::Vector2d(3.0, 0.0) : Eigen::Vector2d(1.5, 0.0);
  if (!o.ball.empty()) {
    const auto fields = static_cast<std::size_t>(std::count(o.ball.begin(), o.ball.end(), ',') + 1);
    if (fields != 2 && fields != 4)
      throw DataError("--ball", o.ball, fmt::format("expected X,Y or X,Y,VX,VY, got {} numbers", fields));
    const std::vector<double> v = parse_number_list(o.ball, fields, "--ball");
    ball.p_W = {v[0], v[1]};
    if (v.size() == 4) ball.v_W = {v[2], v[3]};
  }
  s->ball = ball;
  const bool open_field = kick && !o.target.empty();
  if (open_field) {
    if (!o.goal.empty()) throw DataError("--target", o.target, "give either --goal or --target, not both");
    const std::vector<double> v = parse_number_list(o.target, 2, "--target");
    s->kick_target_W = Eigen::Vector2d(v[0], v[1]);
    if ((*s->kick_target_W - ball.p_W).norm() < 0.5)
      throw DataError("--target", o.target, "the target is on the ball; put it at least 0.5 m away");
  } else {
    GoalDef goal;
    goal.center_W = ball.p_W + Eigen::Vector2d(kick ? 11.0 : 20.0, 0.0);
    if (!o.goal.empty()) {
      const std::vector<double> v = parse_number_list(o.goal, 2, "--goal");
      goal.center_W = {v[0], v[1]};
    }
    if (!(o.goal_width > 0) || !std::isfinite(o.goal_width))
      throw DataError("--goal-width", "", fmt::format("must be > 0, got {}", o.goal_width));
    goal.width = o.goal_width;
    s->goal = goal;
  }
  if (o.distance != 0.0) {
    if (!open_field) throw DataError("--distance", "", "needs --target (distance control is for an open field)");
    s->kick_distance = o.distance;
  }
  const CharacterModel& model = s->character.bodies.empty() ? default_character() : s->character;
  if (!o.walk_controller.empty()) s->controller = load_walk_controller_file(o.walk_controller, model);
  apply_balance_choice(c.balance, !c.character_file.empty(), s);
  if (!c.controller_file.empty()) s->soccer = load_soccer_controller_file(c.controller_file);
}

int finish(const CommonOptions& o, const ScenarioReport& r) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!o.svg.empty()) write_run_plot(r, o.svg);
  const std::string json = report_to_json(r);
  if (o.report == "-") {
    std::printf("%s\n", json.c_str());
    if (std::fflush(stdout) != 0) throw DataError("--report", "-", "could not write to standard output");
  } else if (!o.report.empty()) {
    std::ofstream out(o.report);
    out << json << "\n";
    out.flush();
    if (!out) throw DataError("--report", o.report, "could not write the report (disk full?)");
  }
  std::fprintf(stderr, "%s on %s: %.1f s simulated in %.1f s (%.1fx real time), %d steps, %.2f m at %.2f m/s: %s%s\n",
               r.scenario.c_str(), r.backend.c_str(), r.sim_time, r.wall_time, r.real_time_factor, r.steps_taken,
               r.distance, r.mean_speed, r.success ? "success" : "failure",
               r.fell ? fmt::format(" (fell at {:.2f} s: {})", *r.fall_time, r.fall_reason).c_str() : "");
  if (r.ball)
    std::fprintf(stderr, "ball: %d touches, first at %s, max %.2f m from the COM after it, %.2f m/s after it, max speed %.2f m/s\n",
                 r.ball->touches, r.ball->first_touch_time ? fmt::format("{:.2f} s", *r.ball->first_touch_time).c_str() : "-",
                 r.ball->max_distance_from_com, r.ball->mean_speed_after_first_touch, r.ball->max_speed);
  if (r.kick)
    std::fprintf(stderr, "kick: %s foot at %.2f s, foot %.2f m/s, ball %.2f m/s, direction %.3f rad, rest distance %s\n",
                 r.kick->leg == Side::kLeft ? "left" : "right", r.kick->contact_time.value_or(0.0), r.kick->foot_speed, r.kick->ball_speed, r.kick->launch_direction,
                 r.kick->rest_distance ? fmt::format("{:.2f} m", *r.kick->rest_distance).c_str() : "-");
  if (r.goal)
    std::fprintf(stderr, "goal: %s%s\n", r.goal->scored ? fmt::format("scored at {:.2f} s", *r.goal->time).c_str() : "not scored",
                 r.goal->lateral_miss ? fmt::format(", crossed the line {:+.2f} m from the centre", *r.goal->lateral_miss).c_str() : "");
  return r.success ? 0 : 1;
}

}  // namespace soccerbiped::examples
