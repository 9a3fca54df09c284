#pragma once
// An SVG plot of an optimisation's history: every candidate's score per
// generation (dots), the best so far (line) and the base files' score
// (dashed). The score is the objective in the study's own sense: up is
// better for a maximised statistic, down for a minimised one.

#include <filesystem>
#include <string>
#include <vector>

#include "history.hpp"
#include "study.hpp"

namespace soccerbiped::optimize {

std::string history_svg(const Study& study, const std::vector<Evaluation>& evaluations);
void write_history_svg(const Study& study, const std::vector<Evaluation>& evaluations, const std::filesystem::path& path);

}  // namespace soccerbiped::optimize
