#pragma once
/// @file
/// Reading and validating walk controller files (schema "soccerbiped.controller/1").

#include <string>

#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"

namespace soccerbiped {

/// Loads a controller for `model`. Throws DataError naming the file, the JSON
/// path and the reason (unknown joint, non-increasing knots, bad mode, ...).
WalkControllerDef load_walk_controller_file(const std::string& path, const CharacterModel& model);
WalkControllerDef parse_walk_controller(const std::string& json_text, const std::string& source,
                                        const CharacterModel& model);

/// The built-in walk (data/controllers/walk.json): one mirrored state per step.
WalkControllerDef default_walk_controller(const CharacterModel& model);
const std::string& default_walk_controller_json();
/// The 4-state walk of SIMBICON's soccer extension (data/controllers/walk4.json): per step a timed
/// state, then one that ends at swing-foot contact.
const std::string& four_state_walk_controller_json();
/// The footstep walk (data/controllers/walk_capture_point.json): the capture-point
/// balance strategy, tuned on human_feet_character().
WalkControllerDef capture_point_walk_controller(const CharacterModel& model);
const std::string& capture_point_walk_controller_json();

}  // namespace soccerbiped
