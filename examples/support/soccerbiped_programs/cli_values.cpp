#include "soccerbiped_programs/cli_values.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0')
      throw DataError(option, text, fmt::format("'{}' is not a number", item));
    if (!std::isfinite(v)) throw DataError(option, text, fmt::format("'{}' is not a finite number", item));
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count)
    throw DataError(option, text, fmt::format("expected {} comma-separated numbers, got {}", count, out.size()));
  return out;
}

double require_finite(double value, const std::string& option) {
  if (!std::isfinite(value)) throw DataError(option, "", fmt::format("must be a finite number, got {}", value));
  return value;
}

double require_positive(double value, const std::string& option) {
  require_finite(value, option);
  if (!(value > 0)) throw DataError(option, "", fmt::format("must be > 0, got {}", value));
  return value;
}

void apply_solver_options(const std::string& solver, int iterations, WorldConfig* world) {
  if (solver != "exact" && solver != "iterative")
    throw DataError("--solver", solver, "unknown solver (expected exact or iterative)");
  world->iterative_solver = solver == "iterative";
  if (iterations < 0 || iterations > 10000)
    throw DataError("--solver-iterations", "", fmt::format("must be in [1, 10000] (or 0: the default), got {}", iterations));
  if (iterations > 0) world->solver_iterations = iterations;
}

}  // namespace soccerbiped
