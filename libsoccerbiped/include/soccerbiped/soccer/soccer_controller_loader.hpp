#pragma once
/// @file
/// Loads and validates soccer skill files (schema "soccerbiped.soccer/1").
/// Errors name the file and the JSON path (DataError).

#include <string>
#include <vector>

#include "soccerbiped/soccer/soccer_controller_def.hpp"

namespace soccerbiped {

/// Parses a skill document; `source` names it in errors. A field the file
/// leaves out keeps its default; `missing`, if given, receives the JSON path
/// of each one (of the sections the file has).
SoccerControllerDef parse_soccer_controller(const std::string& json_text, const std::string& source,
                                            std::vector<std::string>* missing = nullptr);
SoccerControllerDef load_soccer_controller_file(const std::string& path);
/// Every field of `def` as a skill document (what a file would say to give exactly `def`).
std::string soccer_controller_to_json(const SoccerControllerDef& def);

/// The built-in controllers/dribble.json and controllers/kick.json, and their text.
SoccerControllerDef default_dribble_controller();
SoccerControllerDef default_kick_controller();
const std::string& default_dribble_controller_json();
const std::string& default_kick_controller_json();

}  // namespace soccerbiped
