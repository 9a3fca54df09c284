#include "soccerbiped_programs/balance_choice.hpp"

#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

void apply_balance_choice(const std::string& balance, bool own_character, Scenario* s) {
  if (balance.empty()) return;
  if (balance != "simbicon" && balance != "capture-point")
    throw DataError("--balance", balance, "unknown balance strategy (expected simbicon or capture-point)");
  const bool footstep_walk = balance == "capture-point";
  if (footstep_walk && !own_character) s->character = human_feet_character();
  const CharacterModel& model = s->character.bodies.empty() ? default_character() : s->character;
  if (!s->controller)
    s->controller = footstep_walk ? capture_point_walk_controller(model) : default_walk_controller(model);
  s->controller->balance = footstep_walk ? BalanceStrategyKind::kCapturePoint : BalanceStrategyKind::kSimbicon;
}

}  // namespace soccerbiped
