// The step-timing problem against brute force, and the swing path's minimum-jerk segments.

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "soccerbiped/control/step_timing.hpp"
#include "soccerbiped/control/swing_trajectory.hpp"

using namespace soccerbiped;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The best cost on a grid over the box (step 1 cm, τ in 200 steps), refined once around its best point.
double brute_force(const StepTimingProblem& p) {
  double best = 1e300;
  Vector2d best_u = p.u_min;
  double best_tau = p.tau_min;
  auto scan = [&](Vector2d lo, Vector2d hi, double tlo, double thi, int n) {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k) {
          const Vector2d u(lo.x() + (hi.x() - lo.x()) * i / n, lo.y() + (hi.y() - lo.y()) * j / n);
          const double tau = tlo + (thi - tlo) * k / n;
          const double c = step_timing_cost(p, u, tau);
          if (c < best) best = c, best_u = u, best_tau = tau;
        }
  };
  scan(p.u_min, p.u_max, p.tau_min, p.tau_max, 60);
  for (int round = 0; round < 3; ++round) {
    const Vector2d span = (p.u_max - p.u_min) / std::pow(20.0, round + 1);
    const double tspan = (p.tau_max - p.tau_min) / std::pow(20.0, round + 1);
    scan((best_u - span).cwiseMax(p.u_min), (best_u + span).cwiseMin(p.u_max), std::max(p.tau_min, best_tau - tspan),
         std::min(p.tau_max, best_tau + tspan), 40);
  }
  return best;
}

}  // namespace

TEST_CASE("step timing: unconstrained, the footstep, the time and the offset share the error by their weights") {
  StepTimingProblem p;
  p.a = Vector2d(0.1, 0.02);
  p.u_nom = Vector2d(0.4, -0.2);
  p.tau_nom = std::exp(3.2 * 0.5);
  p.b_nom = Vector2d(0.4 / (p.tau_nom - 1.0), 0.2 / (1.0 + p.tau_nom));
  const StepTimingSolution s = solve_step_timing(p);
  // At the optimum the gradient vanishes: α_u(u − u_n) = α_b(b − b_n) and α_τ(τ − τ_n) = −α_b a·(b − b_n).
  CHECK((p.w_u.cwiseProduct(s.u - p.u_nom) - p.w_b * (s.b - p.b_nom)).norm() < 1e-9);
  CHECK(p.w_tau * (s.tau - p.tau_nom) + p.w_b * p.a.dot(s.b - p.b_nom) == Approx(0.0).margin(1e-9));
  CHECK((s.b - (p.a * s.tau - s.u)).norm() < 1e-12);
  // A heavy footstep weight keeps the foot where it was asked.
  p.w_u = Vector2d::Constant(1e4);
  CHECK((solve_step_timing(p).u - p.u_nom).norm() < 1e-3);
}

TEST_CASE("step timing: with bounds active the exact solution matches brute force") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    StepTimingProblem p;
    p.a = Vector2d(0.3 * U(rng), 0.2 * U(rng));
    p.u_nom = Vector2d(0.4 + 0.5 * U(rng), -0.2 + 0.3 * U(rng));
    p.tau_nom = std::exp(3.2 * (0.55 + 0.2 * U(rng)));
    p.b_nom = Vector2d(0.1 + 0.1 * U(rng), 0.05 * U(rng));
    p.u_min = Vector2d(-0.2, -0.45);
    p.u_max = Vector2d(0.7, -0.08);
    p.tau_min = std::exp(3.2 * 0.45);
    p.tau_max = std::exp(3.2 * 0.8);
    p.w_u = Vector2d(std::pow(10.0, 2.0 * U(rng)), std::pow(10.0, 2.0 * U(rng)));
    p.w_tau = std::pow(10.0, U(rng));
    p.w_b = std::pow(10.0, U(rng));
    const StepTimingSolution s = solve_step_timing(p);
    INFO("trial " << trial);
    REQUIRE(s.u.x() >= p.u_min.x() - 1e-9);
    REQUIRE(s.u.x() <= p.u_max.x() + 1e-9);
    REQUIRE(s.u.y() >= p.u_min.y() - 1e-9);
    REQUIRE(s.u.y() <= p.u_max.y() + 1e-9);
    REQUIRE(s.tau >= p.tau_min - 1e-9);
    REQUIRE(s.tau <= p.tau_max + 1e-9);
    CHECK(s.cost <= brute_force(p) + 1e-9);
  }
}

TEST_CASE("min-jerk segment: ends where asked at the asked velocity, and is smooth when re-planned every tick") {
  const double dt = 0.0005;
  PathState s;
  s.p = Vector3d(0.0, 0.2, 0.05);
  s.v = Vector3d(0.5, 0.0, 0.0);
  const Vector3d target(0.45, 0.2, 0.05), v_end(0.0, 0.0, 0.0);
  double peak_a = 0.0;
  for (int i = 0; i < 800; ++i) {  // 0.4 s, re-planned each tick over the time left
    s = min_jerk_step(s, target, v_end, 0.4 - i * dt, dt);
    peak_a = std::max(peak_a, s.a.norm());
  }
  CHECK((s.p - target).norm() < 1e-6);
  CHECK(s.v.norm() < 1e-6);
  CHECK(peak_a < 30.0);  // 0.45 m in 0.4 s from 0.5 m/s needs about 10 m/s²
  // Passing a point at a velocity: a ball touch.
  PathState t;
  const Vector3d through(0.3, 0.0, 0.11), v_touch(1.2, 0.0, 0.0);
  for (int i = 0; i < 400; ++i) t = min_jerk_step(t, through, v_touch, 0.2 - i * dt, dt);
  CHECK((t.p - through).norm() < 1e-6);
  CHECK((t.v - v_touch).norm() < 1e-6);
}

TEST_CASE("swing height: up to the clearance and back to the ground within the step") {
  CHECK(swing_height(0.0, 0.08, 0.7) == 0.0);
  CHECK(swing_height(1.0, 0.08, 0.7) == 0.0);
  const double apex_s = std::pow(0.5, 1.0 / 0.7);  // π·s^0.7 = π/2
  CHECK(swing_height(apex_s, 0.08, 0.7) == Approx(0.08));
  CHECK(swing_height_rate(apex_s, 0.08, 0.7) == Approx(0.0).margin(1e-12));
  // The rate is the height's derivative.
  const double s = 0.3, h = 1e-6;
  CHECK(swing_height_rate(s, 0.08, 0.7) ==
        Approx((swing_height(s + h, 0.08, 0.7) - swing_height(s - h, 0.08, 0.7)) / (2 * h)).epsilon(1e-5));
}
