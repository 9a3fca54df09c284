// Catmull-Rom curves and the stable PD law.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/control/curve.hpp"
#include "soccerbiped/control/pd_servo.hpp"

using namespace soccerbiped;

TEST_CASE("Catmull-Rom curves pass through their knots and clamp at the ends") {
  const CatmullRomCurve c({{0.0, 1.0}, {0.5, 2.0}, {1.0, 0.0}});
  CHECK(c.evaluate(-1.0) == 1.0);
  CHECK(c.evaluate(0.0) == 1.0);
  CHECK(c.evaluate(0.5) == Approx(2.0));
  CHECK(c.evaluate(1.0) == 0.0);
  CHECK(c.evaluate(2.0) == 0.0);
  // Hand computation at t = 0.25: segment 0, tangents m0 = 2·0.5 = 1 (one-sided),
  // m1 = (0 − 1)/(1 − 0)·0.5 = −0.5; Hermite at s = 0.5 gives 0.5·1 + 0.125·1 + 0.5·2 − 0.125·(−0.5).
  CHECK(c.evaluate(0.25) == Approx(0.5 + 0.125 + 1.0 + 0.0625));
  CHECK(CatmullRomCurve().evaluate(0.3) == 0.0);
  CHECK(CatmullRomCurve({{0.2, 0.7}}).evaluate(0.9) == 0.7);
  // Two knots: a straight line.
  CHECK(CatmullRomCurve({{0.0, -0.1}, {1.0, 0.1}}).evaluate(0.75) == Approx(0.05));
}

TEST_CASE("the stable PD equals the explicit law as dt goes to 0") {
  const PdGains g{300.0, 30.0};
  const double explicit_tau = 300.0 * 0.2 - 30.0 * 1.5;
  CHECK(stable_pd_axis(g, 0.2, 1.5, 0.0, 0.05, 1e-9) == Approx(explicit_tau).epsilon(1e-6));
  // By hand at dt = 1/2000, I = 0.002: (60 − 45 − 300·0.0005·1.5) / (1 + (30 + 0.15)·0.0005/0.002).
  const double expected = (60.0 - 45.0 - 0.225) / (1.0 + 30.15 * 0.0005 / 0.002);
  CHECK(stable_pd_axis(g, 0.2, 1.5, 0.0, 0.002, 0.0005) == Approx(expected));
}

TEST_CASE("the stable PD keeps a light body stable where the explicit PD blows up") {
  // A 0.002 kg·m² body (a foot) on a 300/30 servo at dt = 1/2000: kd·dt/I = 7.5.
  auto simulate = [](bool stable) {
    const PdGains g{300.0, 30.0};
    const double inertia = 0.002, dt = 0.0005;
    double theta = 0.1, omega = 0.0, peak = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const double tau = stable ? stable_pd_axis(g, -theta, omega, 0.0, inertia, dt)
                                : g.kp * -theta - g.kd * omega;
      omega += dt * tau / inertia;
      theta += dt * omega;
      peak = std::max(peak, std::abs(theta));
    }
    return std::make_pair(std::abs(theta), peak);
  };
  const auto [explicit_end, explicit_peak] = simulate(false);
  const auto [stable_end, stable_peak] = simulate(true);
  CHECK((explicit_peak > 1e3 || !std::isfinite(explicit_peak)));
  CHECK(stable_peak <= 0.1 + 1e-12);
  CHECK(stable_end < 1e-3);
  CHECK(explicit_pd_ratio({300, 30}, 0.002, 0.0005) == Approx(7.5));
}
