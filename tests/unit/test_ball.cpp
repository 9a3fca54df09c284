// The rolling-resistance law every backend applies to balls.

#include <catch2/catch.hpp>

#include "soccerbiped/model/ball.hpp"

using namespace soccerbiped;

TEST_CASE("a rolling ball's angular velocity has no slip at the contact") {
  const Eigen::Vector3d v(3.0, -1.0, 0.0);
  const Eigen::Vector3d w = rolling_angular_velocity(v, 0.11);
  const Eigen::Vector3d contact_velocity = v + w.cross(Eigen::Vector3d(0, 0, -0.11));
  CHECK(contact_velocity.norm() < 1e-12);
}

TEST_CASE("rolling resistance is rho times the normal force, against the rolling") {
  BallParams p;
  const Eigen::Vector3d w(5.0, 20.0, 3.0);  // includes spin about z
  const double n = p.mass * 9.8;
  const Eigen::Vector3d tau = rolling_resistance_torque(p, w, n, 0.0005);
  CHECK(tau.norm() == Approx(p.rolling_resistance * n));
  CHECK(tau.z() == 0.0);  // spin about the vertical is kept
  const Eigen::Vector3d w_h(5.0, 20.0, 0.0);
  CHECK(tau.normalized().dot(w_h.normalized()) == Approx(-1.0));
}

TEST_CASE("rolling resistance stops the ball instead of reversing it") {
  BallParams p;
  const double dt = 0.0005;
  const double i_contact = p.inertia() + p.mass * p.radius * p.radius;
  const Eigen::Vector3d w(1e-4, 0, 0);
  const Eigen::Vector3d tau = rolling_resistance_torque(p, w, 4.0, dt);
  // One step of this torque brings the rolling rate exactly to zero.
  CHECK((w + tau * dt / i_contact).norm() == Approx(0.0).margin(1e-15));
}

TEST_CASE("no ground contact, no rolling resistance") {
  BallParams p;
  CHECK(rolling_resistance_torque(p, Eigen::Vector3d(10, 0, 0), 0.0, 0.0005).isZero());
  CHECK(rolling_resistance_torque(p, Eigen::Vector3d::Zero(), 4.0, 0.0005).isZero());
}

TEST_CASE("the documented deceleration follows from the defaults") {
  BallParams p;
  // Rolling shell: a = ρ·g / (r·(1 + I/(m r²))) = 0.6·ρ·g/r.
  const double a = p.rolling_resistance * 9.8 / (p.radius * (1.0 + p.inertia_factor));
  CHECK(a == Approx(0.5345).epsilon(1e-3));
}
