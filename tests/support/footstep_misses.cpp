#include "footstep_misses.hpp"

#include <algorithm>

namespace soccerbiped::testing {

std::vector<double> footstep_misses(const ScenarioReport& report) {
  std::vector<double> e;
  for (const Footstep& f : report.footsteps)
    if (f.target_W) e.push_back((f.p_W - *f.target_W).head<2>().norm());
  return e;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double largest(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

}  // namespace soccerbiped::testing
