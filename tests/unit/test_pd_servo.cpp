// The orientation error the servos act on, against hand-computed values.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/control/pd_servo.hpp"

using namespace soccerbiped;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST_CASE("rotation error: one axis") {
  const Vector3d e = rotation_error(Quaterniond::Identity(), Quaterniond(AngleAxisd(0.5, Vector3d::UnitZ())));
  CHECK(e.isApprox(Vector3d(0, 0, 0.5)));
}

TEST_CASE("rotation error: a general 3D error is the rotation vector between the poses") {
  const Vector3d axis = Vector3d(1, 2, 2) / 3.0;
  const Vector3d e = rotation_error(Quaterniond(AngleAxisd(0.1, axis)), Quaterniond(AngleAxisd(0.3, axis)));
  CHECK(e.isApprox(0.2 * axis, 1e-12));
  // Non-coaxial: error = log(q_des · q⁻¹), checked against Eigen's angle-axis.
  const Quaterniond q(AngleAxisd(0.4, Vector3d::UnitX()));
  const Quaterniond q_des(AngleAxisd(0.7, Vector3d::UnitY()));
  const AngleAxisd expected(q_des * q.conjugate());
  CHECK(rotation_error(q, q_des).isApprox(expected.angle() * expected.axis(), 1e-12));
}

TEST_CASE("rotation error takes the short way round") {
  const Vector3d e =
      rotation_error(Quaterniond(AngleAxisd(-3.0, Vector3d::UnitZ())), Quaterniond(AngleAxisd(3.0, Vector3d::UnitZ())));
  // From −3 to +3 rad the short way is −(2π − 6) rad.
  CHECK(e.z() == Approx(6.0 - 2.0 * M_PI));
  CHECK(e.head<2>().norm() < 1e-12);
}

TEST_CASE("rotation error of a tiny rotation is its rotation vector") {
  const Vector3d e = rotation_error(Quaterniond::Identity(), Quaterniond(AngleAxisd(1e-14, Vector3d::UnitY())));
  CHECK(e.y() == Approx(1e-14));
}
