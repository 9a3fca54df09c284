// The quaternion PD torque against hand-computed values.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/control/pd_servo.hpp"

using namespace soccerbiped;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST_CASE("PD torque: proportional part on one axis") {
  const PdGains g{300.0, 30.0};
  const Vector3d tau = pd_torque(g, Quaterniond::Identity(), Vector3d::Zero(),
                                 Quaterniond(AngleAxisd(0.5, Vector3d::UnitZ())));
  CHECK(tau.isApprox(Vector3d(0, 0, 150.0)));
}

TEST_CASE("PD torque: damping part") {
  const PdGains g{300.0, 30.0};
  const Vector3d tau = pd_torque(g, Quaterniond::Identity(), Vector3d(1.0, -2.0, 0.5),
                                 Quaterniond::Identity(), Vector3d(0.5, 0.0, 0.0));
  CHECK(tau.isApprox(Vector3d(30 * (0.5 - 1.0), 30 * 2.0, 30 * -0.5)));
}

TEST_CASE("PD torque: a general 3D error is the rotation vector between the poses") {
  const Vector3d axis = Vector3d(1, 2, 2) / 3.0;
  const PdGains g{100.0, 0.0};
  const Vector3d tau = pd_torque(g, Quaterniond(AngleAxisd(0.1, axis)), Vector3d::Zero(),
                                 Quaterniond(AngleAxisd(0.3, axis)));
  CHECK(tau.isApprox(100.0 * 0.2 * axis, 1e-12));
  // Non-coaxial: error = log(q_des · q⁻¹), checked against Eigen's angle-axis.
  const Quaterniond q(AngleAxisd(0.4, Vector3d::UnitX()));
  const Quaterniond q_des(AngleAxisd(0.7, Vector3d::UnitY()));
  const AngleAxisd e(q_des * q.conjugate());
  const Vector3d tau2 = pd_torque(g, q, Vector3d::Zero(), q_des);
  CHECK(tau2.isApprox(100.0 * e.angle() * e.axis(), 1e-12));
}

TEST_CASE("PD torque takes the short way round") {
  const PdGains g{1.0, 0.0};
  const Vector3d tau = pd_torque(g, Quaterniond(AngleAxisd(-3.0, Vector3d::UnitZ())),
                                 Vector3d::Zero(), Quaterniond(AngleAxisd(3.0, Vector3d::UnitZ())));
  // From −3 to +3 rad the short way is −(2π − 6) rad.
  CHECK(tau.z() == Approx(6.0 - 2.0 * M_PI));
  CHECK(tau.head<2>().norm() < 1e-12);
}
