#pragma once
/// @file
/// The report as one JSON object (schema "soccerbiped.report/1"). Fields are
/// added, never renamed.

#include <string>
#include <vector>

#include "soccerbiped/sim/report.hpp"

namespace soccerbiped {

/// The report as indented JSON text. A NaN or infinite number is written as
/// null (JSON has no such numbers) and named in "warnings".
std::string report_to_json(const ScenarioReport& report);

/// JSON pointers (into report_to_json's object) of the numbers that are NaN
/// or infinite; empty for a sound run.
std::vector<std::string> non_finite_numbers(const ScenarioReport& report);

}  // namespace soccerbiped
