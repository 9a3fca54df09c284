#pragma once
/// @file
/// The report as one JSON object (schema "soccerbiped.report/1"). Fields are
/// added, never renamed.

#include <string>

#include "soccerbiped/sim/report.hpp"

namespace soccerbiped {

std::string report_to_json(const ScenarioReport& report);

}  // namespace soccerbiped
