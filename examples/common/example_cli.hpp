#pragma once
// The command-line options every example program shares (DESIGN.md), and the
// report/exit-status conventions: 0 task done, 1 task failed, 2 bad input.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped::examples {

struct CommonOptions {
  std::string backend = "ode";
  double duration = 20.0;
  double dt = 1.0 / 2000.0;
  unsigned seed = 0;
  std::vector<std::string> pushes;  // "T,FX,FY,FZ,DUR"
  std::string contact = "engine";
  std::string balance;              // "simbicon", "capture-point" or "" (the walk file's)
  std::string character_file, controller_file;
  std::string report;               // FILE or "-"
  std::string trace;
  std::string svg;                  // top-down plot FILE.svg
  std::string solver = "exact";     // "exact" or "iterative" (ODE's QuickStep)
  int solver_iterations = 0;        // 0: the world's default
};

/// The soccer programs' options (dribble, kick).
struct SoccerOptions {
  std::string ball;        // "X,Y[,VX,VY]"
  std::string goal;        // "X,Y"
  double goal_width = 7.32;
  std::string target;      // "X,Y": kick on an open field
  double distance = 0.0;   // commanded kick distance [m], 0: none
  std::string walk_controller;
};

/// Low-gain control and feedback error learning (every program).
struct LearningOptions {
  std::string fel;         // "on", "off" or "" (the controller's)
  double gain_scale = 1.0;
  std::string fel_load, fel_save;
};

/// The walk's own options (soccerbiped-walk; the viewer's --scenario walk).
struct WalkOptions {
  double speed = -1.0;     // set only when --speed is given
  double heading = 0.0;
  std::vector<std::string> turns, speeds, laterals;  // "T,RAD", "T,V", "T,V"
  std::vector<std::string> footsteps;  // "X,Y", in order
  double footsteps_from = 5.0;
};

/// Adds the shared options to `app`.
void add_common_options(CLI::App& app, CommonOptions& o, const BackendRegistry& backends);

/// Fills the scenario fields the shared options define; throws DataError for bad values.
void apply_common_options(const CommonOptions& o, const BackendRegistry& backends, Scenario* scenario);

/// Adds the soccer options; `kick` adds --target and --distance.
void add_soccer_options(CLI::App& app, SoccerOptions& o, bool kick);

/// Adds --fel, --gain-scale, --fel-load and --fel-save.
void add_learning_options(CLI::App& app, LearningOptions& o);

/// Fills the scenario's gain scale and learning settings; throws DataError for bad values.
void apply_learning_options(const LearningOptions& o, Scenario* s);

/// Adds the walk options (--speed, --heading, --turn, --speed-at,
/// --sideways-at, --footstep, --footsteps-from).
void add_walk_options(CLI::App& app, WalkOptions& o);

/// Fills the walk targets; throws DataError for bad values.
void apply_walk_options(const CLI::App& app, const WalkOptions& o, Scenario* s);

/// Fills the soccer part of the scenario: skill, ball, goal (defaults from
/// DESIGN.md and the issue: dribble ball 1.5 m ahead, goal 20 m beyond it;
/// kick ball 3 m ahead, goal 11 m beyond it), skill file from --controller.
void apply_soccer_options(const CommonOptions& c, const SoccerOptions& o, ScenarioSkill skill, Scenario* s);

/// Writes the report (to stdout for "-", else to the file) and a human summary
/// on stderr; returns the exit status (0 success, 1 failure).
int finish(const CommonOptions& o, const ScenarioReport& report);

/// The exit statuses of every program: 0 success, 1 the run failed (a fall,
/// no goal), 2 bad input, 3 an internal error (a bug: please report it).
constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;

/// Parses the command line, runs `body` and maps every exception to an exit
/// status with a message on stderr: a CLI11 parse error or a DataError → 2,
/// any other exception → 3; --help returns 0.
template <typename Body>
int guarded_main(CLI::App& app, int argc, char** argv, Body body);

}  // namespace soccerbiped::examples

#include "example_cli_inl.hpp"
