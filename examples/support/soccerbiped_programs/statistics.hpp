#pragma once
/// @file
/// Small statistics for evaluation tables: the Wilson score interval of a
/// success rate (honest at 0/n and n/n, where the normal approximation gives a
/// zero-width interval) and the median.

#include <vector>

namespace soccerbiped {

/// The standard normal quantile for a two-sided 95% interval.
inline constexpr double kZ95 = 1.959963984540054;

/// A closed interval of proportions, 0 <= lower <= upper <= 1.
struct ProportionInterval {
  double lower = 0.0;
  double upper = 1.0;
};

/// Wilson score interval for `successes` out of `trials` at normal quantile
/// `z` (kZ95 for 95%):
///   centre = (p + z²/2n) / (1 + z²/n),
///   half   = z / (1 + z²/n) · sqrt(p(1−p)/n + z²/4n²),   p = successes / trials.
/// No trials: [0, 1]. Throws std::invalid_argument unless
/// 0 <= successes <= trials and z > 0.
ProportionInterval wilson_interval(int successes, int trials, double z = kZ95);

/// The median (the mean of the two middle values for an even count); NaN when
/// `values` is empty. NaN entries are not allowed (filter them first).
double median(std::vector<double> values);

}  // namespace soccerbiped
