#pragma once
// Measures of a run's requested footsteps, shared by the scenario tests.

#include <vector>

#include "soccerbiped/sim/report.hpp"

namespace soccerbiped::testing {

/// Landing misses [m] (horizontal) of the requested footsteps, in plan order.
std::vector<double> footstep_misses(const ScenarioReport& report);
/// The median of a non-empty list (the upper one of an even count).
double median(std::vector<double> values);
/// The largest of a non-empty list.
double largest(const std::vector<double>& values);

}  // namespace soccerbiped::testing
