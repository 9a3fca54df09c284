#pragma once
// The programs' --balance option: which balance strategy the walk uses, and
// with it the built-in walk file and character that strategy is tuned on.

#include <string>

#include "soccerbiped/sim/scenario.hpp"

namespace soccerbiped {

/// Applies --balance to a scenario: "" changes nothing; "simbicon" or
/// "capture-point" sets the walk file's strategy (the scenario's walk file, or
/// the built-in one of that strategy); "capture-point" with no character of
/// the scenario's own also picks the human-feet character. Throws DataError
/// ("--balance") for another name. Call it after the character and walk file are set.
void apply_balance_choice(const std::string& balance, bool own_character, Scenario* scenario);

}  // namespace soccerbiped
