#pragma once
/// @file
/// Reading and validating character files (schema "soccerbiped.character/1").

#include <string>

#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

/// Loads a character file. Throws DataError naming the file, the JSON path and
/// the reason for every problem: unreadable file, malformed JSON, a missing
/// field, a wrong type, a non-positive mass or inertia, an unknown joint type,
/// an unknown body, limits out of order, a body with two parents, ...
CharacterModel load_character_file(const std::string& path);

/// Parses a character document held in memory; `source` names it in errors.
CharacterModel parse_character(const std::string& json_text, const std::string& source);

/// The built-in 90 kg, 15-body, 28-DOF biped (data/characters/biped90.json).
const CharacterModel& default_character();

/// The text of the built-in biped90.json.
const std::string& default_character_json();

/// biped90 with human-sized feet (data/characters/biped90_human_feet.json):
/// 24 × 10 cm soles, the character the footstep walk is tuned on.
const CharacterModel& human_feet_character();
const std::string& human_feet_character_json();

}  // namespace soccerbiped
