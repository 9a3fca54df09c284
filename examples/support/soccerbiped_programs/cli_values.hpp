#pragma once
/// @file
/// Parsing of the example programs' composite command-line values, shared so
/// every program reports bad input the same way (DataError naming the option).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/world/world_config.hpp"

namespace soccerbiped {

/// Parses "a,b,c" into exactly `count` finite numbers. Throws DataError whose
/// source is `option` (e.g. "--push") and whose reason says what is wrong.
std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& option);

/// A finite number check for plain numeric options; throws DataError naming `option`.
double require_finite(double value, const std::string& option);
/// > 0 and finite.
double require_positive(double value, const std::string& option);

/// --solver exact|iterative and --solver-iterations N (0: keep the world's)
/// into `world`; throws DataError naming the option.
void apply_solver_options(const std::string& solver, int iterations, WorldConfig* world);

}  // namespace soccerbiped
