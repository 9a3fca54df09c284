#pragma once
/// @file
/// Loads and validates soccer skill files (schema "soccerbiped.soccer/1").
/// Errors name the file and the JSON path (DataError).

#include <string>

#include "soccerbiped/soccer/soccer_controller_def.hpp"

namespace soccerbiped {

SoccerControllerDef parse_soccer_controller(const std::string& json_text, const std::string& source);
SoccerControllerDef load_soccer_controller_file(const std::string& path);
/// The built-in controllers/dribble.json and controllers/kick.json.
SoccerControllerDef default_dribble_controller();
SoccerControllerDef default_kick_controller();

}  // namespace soccerbiped
