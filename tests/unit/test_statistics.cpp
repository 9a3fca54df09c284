// The Wilson score interval against values worked out by hand, and the median.
//
// With z = 1.959964, z² = 3.841459:
//   0/10:  p = 0, so centre = half = (z²/20) / (1 + z²/10) and the interval is
//          [0, (z²/10) / (1 + z²/10)] = [0, 0.384146 / 1.384146] = [0, 0.277533].
//   10/10: the mirror image, [1 − 0.277533, 1] = [0.722467, 1].
//   5/10:  centre 0.5; half = z / 1.384146 · sqrt(0.025 + z²/400)
//          = 1.416010 · sqrt(0.034604) = 1.416010 · 0.186020 = 0.263407,
//          so [0.236593, 0.763407].
//   45/50: p = 0.9, 1 + z²/50 = 1.076829; centre = (0.9 + z²/100) / 1.076829
//          = 0.938415 / 1.076829 = 0.871461; half = z / 1.076829 ·
//          sqrt(0.09/50 + z²/10000) = 1.820127 · sqrt(0.002184146) = 0.085063,
//          so [0.786398, 0.956524].

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "soccerbiped_programs/statistics.hpp"

using namespace soccerbiped;

TEST_CASE("Wilson interval matches hand-computed values") {
  const ProportionInterval none = wilson_interval(0, 10);
  CHECK(none.lower == 0.0);
  CHECK(none.upper == Approx(0.277533).margin(2e-6));

  const ProportionInterval all = wilson_interval(10, 10);
  CHECK(all.lower == Approx(0.722467).margin(2e-6));
  CHECK(all.upper == 1.0);

  const ProportionInterval half = wilson_interval(5, 10);
  CHECK(half.lower == Approx(0.236593).margin(2e-6));
  CHECK(half.upper == Approx(0.763407).margin(2e-6));

  const ProportionInterval most = wilson_interval(45, 50);
  CHECK(most.lower == Approx(0.786398).margin(2e-6));
  CHECK(most.upper == Approx(0.956524).margin(2e-6));
}

TEST_CASE("Wilson interval: no trials, narrower with more trials, bad counts") {
  const ProportionInterval empty = wilson_interval(0, 0);
  CHECK(empty.lower == 0.0);
  CHECK(empty.upper == 1.0);
  const ProportionInterval few = wilson_interval(9, 10), many = wilson_interval(900, 1000);
  CHECK(many.upper - many.lower < few.upper - few.lower);
  CHECK(many.lower < 0.9);
  CHECK(many.upper > 0.9);
  CHECK_THROWS_AS(wilson_interval(11, 10), std::invalid_argument);
  CHECK_THROWS_AS(wilson_interval(-1, 10), std::invalid_argument);
  CHECK_THROWS_AS(wilson_interval(1, 10, 0.0), std::invalid_argument);
}

TEST_CASE("median of odd and even counts, and of nothing") {
  CHECK(median({3.0, 1.0, 2.0}) == 2.0);
  CHECK(median({4.0, 1.0, 3.0, 2.0}) == 2.5);
  CHECK(median({7.0}) == 7.0);
  CHECK(std::isnan(median({})));
  CHECK_THROWS_AS(median({1.0, std::nan("")}), std::invalid_argument);
}
