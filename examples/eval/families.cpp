#include "families.hpp"

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::eval {

const std::vector<FamilyDef>& families() {
  static const std::vector<FamilyDef> all = {walk_push_family(), push_bisect_family(), walk_speed_family(), footsteps_family(), footsteps_width_family(), footsteps_turn_family(), footsteps_fresh_family(), footsteps_manoeuvre_family(), footsteps_manoeuvre_hard_family(), footsteps_aside_family(), kick_family(), kick_long_family(), kick_aim_family(),
                                             kick_distance_family(), dribble_family(), moving_ball_family()};
  return all;
}

const FamilyDef& find_family(const std::string& name) {
  std::string known;
  for (const FamilyDef& f : families()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw DataError("--family", "", "unknown family '" + name + "' (known: " + known + ")");
}

}  // namespace soccerbiped::eval
