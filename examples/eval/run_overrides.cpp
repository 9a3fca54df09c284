#include "run_overrides.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped_programs/balance_choice.hpp"
#include "soccerbiped_programs/cli_values.hpp"

namespace soccerbiped::eval {
namespace {

std::string read_text(const std::string& path, const std::string& option) {
  std::ifstream in(path);
  if (!in) throw DataError(option, path, "cannot open file for reading");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void RunOverrides::apply(Scenario* s) const {
  apply_balance_choice(balance, false, s);  // may choose the character the walk file is read for
  if (!walk_json.empty()) {
    const CharacterModel& model = s->character.bodies.empty() ? default_character() : s->character;
    s->controller = parse_walk_controller(walk_json, walk_path, model);
    apply_balance_choice(balance, false, s);  // --balance sets the file's strategy
  }
  if (skill) s->soccer = *skill;
  s->contact = contact;
  if (dt) s->dt = *dt;
  if (gain_scale) s->gain_scale = *gain_scale;
  if (fel) s->fel = *fel;
  apply_solver_options(solver, solver_iterations, &s->world);
}

std::string RunOverrides::replay_options(ReplayProgram program) const {
  std::string options;
  if (!balance.empty()) options += " --balance " + balance;
  if (contact != ContactModel::kEngine) options += fmt::format(" --contact {}", contact_model_name(contact));
  if (dt) options += fmt::format(" --dt {}", *dt);  // the shortest text that reads back as the same double
  if (solver != "exact") options += " --solver " + solver;
  if (solver_iterations > 0) options += fmt::format(" --solver-iterations {}", solver_iterations);
  if (gain_scale) options += fmt::format(" --gain-scale {}", *gain_scale);
  if (fel) options += *fel ? " --fel on" : " --fel off";
  if (!walk_path.empty())
    options += (program == ReplayProgram::kWalk ? " --controller " : " --walk-controller ") + walk_path;
  if (!skill_path.empty()) options += " --controller " + skill_path;
  return options;
}

void load_override_files(const std::string& walk_path, const std::string& skill_path, RunOverrides* o) {
  if (!walk_path.empty()) {
    o->walk_json = read_text(walk_path, "--walk-controller");
    o->walk_path = walk_path;
    parse_walk_controller(o->walk_json, walk_path, default_character());  // bad files fail here, not per trial
  }
  if (!skill_path.empty()) {
    o->skill = parse_soccer_controller(read_text(skill_path, "--skill"), skill_path);
    o->skill_path = skill_path;
  }
}

}  // namespace soccerbiped::eval
