#pragma once
/// @file
/// A top-down SVG plot of a run: the COM path, footsteps (left blue, right
/// red) and requested footsteps, the ball's path, its first touch and the
/// kick, the goal mouth, with a 1 m grid. No dependency beyond fmt.

#include <string>

#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report.hpp"

namespace soccerbiped {

/// The SVG document for `report` (uses its samples and footsteps).
std::string run_plot_svg(const ScenarioReport& report);

/// Writes run_plot_svg to `path`; throws DataError (source "--svg") if it cannot.
void write_run_plot(const ScenarioReport& report, const std::string& path);

}  // namespace soccerbiped
