#include <catch2/catch.hpp>

#include <cmath>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/penalty_contact.hpp"

using namespace soccerbiped;
using Catch::Matchers::Contains;

namespace {

constexpr double kDt = 0.0005;  // [s]

PenaltyContactParams params() { return PenaltyContactParams{}; }

}  // namespace

TEST_CASE("penalty contact: the normal force follows penetration and its rate, and never pulls", "[penalty]") {
  const PenaltyContactParams p = params();
  PenaltyPointMemory m;
  SECTION("above the plane: nothing") {
    CHECK(penalty_contact_force(p, {0, 0, 0.001}, {0, 0, -1}, &m).isZero());
    CHECK_FALSE(m.touching);
  }
  SECTION("at rest 2 mm deep: k·δ") {
    CHECK(penalty_contact_force(p, {0, 0, -0.002}, {0, 0, 0}, &m).z() == Approx(p.k_normal * 0.002));
  }
  SECTION("sinking at 0.1 m/s adds d·δ̇; rising takes it away") {
    const double sinking = penalty_contact_force(p, {0, 0, -0.002}, {0, 0, -0.1}, &m).z();
    PenaltyPointMemory m2;
    const double rising = penalty_contact_force(p, {0, 0, -0.002}, {0, 0, 0.1}, &m2).z();
    CHECK(sinking == Approx(p.k_normal * 0.002 + p.d_normal * 0.1));
    CHECK(rising == Approx(p.k_normal * 0.002 - p.d_normal * 0.1));
  }
  SECTION("rising fast from shallow: zero, not a pull") {
    CHECK(penalty_contact_force(p, {0, 0, -0.0001}, {0, 0, 2.0}, &m).z() == 0.0);
  }
}

TEST_CASE("penalty contact: friction stays in the cone, sticks, slips and sticks again", "[penalty]") {
  const PenaltyContactParams p = params();
  PenaltyPointMemory m;
  const double depth = 0.001;
  const double f_n = p.k_normal * depth;
  // Touch down at x = 0, then drag sideways a little: a stuck spring.
  penalty_contact_force(p, {0, 0, -depth}, {0, 0, 0}, &m);
  Eigen::Vector3d f = penalty_contact_force(p, {0.0005, 0, -depth}, {0, 0, 0}, &m);
  CHECK(f.x() == Approx(-p.k_tangent * 0.0005));
  CHECK(m.anchor_W.x() == 0.0);
  // Drag it far: the force saturates on the cone and the anchor follows.
  f = penalty_contact_force(p, {0.05, 0, -depth}, {0, 0, 0}, &m);
  CHECK(std::hypot(f.x(), f.y()) == Approx(p.mu * f_n));
  CHECK(f.x() < 0.0);
  CHECK(m.anchor_W.x() == Approx(0.05 - p.mu * f_n / p.k_tangent));
  // Back a hair: inside the cone again, stuck at the moved anchor.
  f = penalty_contact_force(p, {0.0499, 0, -depth}, {0, 0, 0}, &m);
  CHECK(std::abs(f.x()) < p.mu * f_n);
  CHECK(f.x() == Approx(-p.k_tangent * (0.0499 - m.anchor_W.x())));
  // Every force of a drag in a circle at speed lies in the cone.
  for (int i = 0; i < 100; ++i) {
    const double a = 0.1 * i;
    f = penalty_contact_force(p, {0.05 * std::cos(a), 0.05 * std::sin(a), -depth}, {-std::sin(a), std::cos(a), 0}, &m);
    CHECK(std::hypot(f.x(), f.y()) <= p.mu * f.z() * (1 + 1e-12));
  }
  // Lift-off releases the anchor; the next touch-down ties it afresh.
  penalty_contact_force(p, {0.2, 0, 0.01}, {0, 0, 0}, &m);
  CHECK_FALSE(m.touching);
  penalty_contact_force(p, {0.3, 0.1, -depth}, {0, 0, 0}, &m);
  CHECK(m.anchor_W.isApprox(Eigen::Vector2d(0.3, 0.1)));
}

TEST_CASE("penalty contact: a dropped point mass bounces back slower than it hit (no energy gained)", "[penalty]") {
  const PenaltyContactParams p = params();
  for (const double mass : {0.25, 1.0, 22.5}) {  // [kg]: a foot point, a foot, a quarter of the biped
    REQUIRE(penalty_contact_stable(p, mass, kDt));
    PenaltyPointMemory m;
    Eigen::Vector3d x(0, 0, 0.05), v(0, 0, 0);
    double impact = 0.0, rebound = 0.0;
    for (int i = 0; i < 4000; ++i) {  // 2 s, semi-implicit Euler as the engines step
      const Eigen::Vector3d f = penalty_contact_force(p, x, v, &m) + Eigen::Vector3d(0, 0, -9.81 * mass);
      v += f / mass * kDt;
      x += v * kDt;
      if (x.z() < 0 && impact == 0.0) impact = -v.z();
      if (x.z() > 0 && impact > 0.0) rebound = std::max(rebound, v.z());
    }
    INFO("mass " << mass << " kg: impact " << impact << " m/s, rebound " << rebound << " m/s");
    CHECK(impact > 0.9);
    CHECK(rebound < impact);
    CHECK(x.z() > -0.01);  // it ends resting near the surface, not sunk through
  }
}

TEST_CASE("penalty contact: parameters are validated and stability is judged", "[penalty]") {
  PenaltyContactParams p;
  CHECK_NOTHROW(p.validate("world.json"));
  p.k_normal = -1.0;
  CHECK_THROWS_WITH(p.validate("world.json"), Contains("world.json: k_normal: must be a finite number >= 0, got -1"));
  p = PenaltyContactParams{};
  p.mu = std::nan("");
  CHECK_THROWS_WITH(p.validate("world.json"), Contains("mu"));
  p = PenaltyContactParams{};
  p.d_normal = 6000.0;  // J2D's damping, at 1/2000 s
  CHECK_FALSE(penalty_contact_stable(p, 1.0, kDt));
  CHECK(penalty_contact_stable(p, 1.0, 5e-5));  // at J2D's 20 kHz
}
