#pragma once
// Every scenario family soccerbiped-eval knows. Adding one is one function
// returning its FamilyDef, in its own file, listed in families().

#include <string>
#include <vector>

#include "family.hpp"

namespace soccerbiped::eval {

/// Walk with one torso push of random direction, force and stride phase;
/// success = no fall.
FamilyDef walk_push_family();
/// For evenly spaced directions, the largest survived torso push by bisection.
FamilyDef push_bisect_family();
/// The walk asked for each of a list of speeds; success = no fall and the
/// mean speed once settled within the tolerance.
FamilyDef walk_speed_family();
/// The walk asked for runs of footsteps of wandering length and width;
/// success = no fall and every step within the tolerance.
FamilyDef footsteps_family();
/// footsteps with the width wandering too, with turning plans, and with every step drawn afresh.
FamilyDef footsteps_width_family();
FamilyDef footsteps_turn_family();
FamilyDef footsteps_fresh_family();
FamilyDef footsteps_manoeuvre_family();
FamilyDef footsteps_manoeuvre_hard_family();
FamilyDef footsteps_aside_family();
/// The soccer skills (soccer_families.cpp): a penalty kick from a random start,
/// an open-field kick of a commanded distance, a dribble, a rolling ball.
FamilyDef kick_family();
FamilyDef kick_long_family();
FamilyDef kick_aim_family();
FamilyDef kick_distance_family();
FamilyDef dribble_family();
FamilyDef moving_ball_family();

/// All families, in the order --help lists them.
const std::vector<FamilyDef>& families();
/// The family called `name`; throws DataError naming --family and the known ones.
const FamilyDef& find_family(const std::string& name);

}  // namespace soccerbiped::eval
