#pragma once
// What a batch changes in every trial's run on top of its family's own setup,
// from the command line: the balance strategy, the feet's contact model, the
// time step, the gains and learning, and the walk and skill files. One struct applies them to the
// scenario and writes them into the replay command, so a trial's replay
// repeats it with the same files (an optimiser's candidates are such files).

#include <optional>
#include <string>

#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"
#include "soccerbiped/world/penalty_ground.hpp"

namespace soccerbiped::eval {

/// The program a trial's replay command runs: its walk file option differs
/// (soccerbiped-walk --controller, the soccer programs --walk-controller).
enum class ReplayProgram { kWalk, kSoccer };

struct RunOverrides {
  std::string balance;                           ///< --balance: "", simbicon or capture-point
  ContactModel contact = ContactModel::kEngine;  ///< --contact
  std::optional<double> dt;                      ///< --dt: physics and control step [s]
  std::string solver = "exact";                  ///< --solver: exact or iterative (ODE's QuickStep)
  int solver_iterations = 0;                     ///< --solver-iterations (0: the world's default)
  std::optional<double> gain_scale;              ///< --gain-scale: multiplies every PD gain
  std::optional<bool> fel;                       ///< --fel on|off: feedback error learning
  /// --walk-controller: the walk file's text and where it came from. Kept as
  /// text: a walk file is read for the character it drives, which --balance may change.
  std::string walk_json, walk_path;
  /// --skill: the kick's or dribble's skill file, and its path.
  std::optional<SoccerControllerDef> skill;
  std::string skill_path;

  /// Sets the scenario's walk, skill, balance, contact, step, gains and learning. Call it after
  /// the family has set everything else. Throws DataError naming the option.
  void apply(Scenario* scenario) const;
  /// The options that repeat these overrides, each with a leading space.
  std::string replay_options(ReplayProgram program) const;
};

/// Reads --walk-controller and --skill into `o` (either path may be empty) and
/// checks them against the default character; throws DataError naming the file.
void load_override_files(const std::string& walk_path, const std::string& skill_path, RunOverrides* o);

}  // namespace soccerbiped::eval
