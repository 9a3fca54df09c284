// Two-link leg IK against forward kinematics.

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/leg_ik.hpp"

using namespace soccerbiped;

TEST_CASE("leg IK puts the ankle on the target, knee forward") {
  const CharacterModel& m = default_character();
  const LegGeometry leg = leg_geometry(m, m.joint_index("rHip"), m.joint_index("rKnee"), m.joint_index("rAnkle"));
  CHECK(leg.thigh == Approx(0.47));
  CHECK(leg.shank_S.norm() == Approx(std::hypot(0.01, 0.46)));
  for (const Eigen::Vector3d target : {Eigen::Vector3d(0.3, -0.1, -0.8), Eigen::Vector3d(-0.25, 0.05, -0.85),
                                       Eigen::Vector3d(0.0, 0.2, -0.7), Eigen::Vector3d(0.1, 0.0, -0.9)}) {
    INFO("target " << target.transpose());
    const LegIkSolution s = solve_leg_ik(leg, target);
    CHECK(s.reachable);
    const Eigen::Vector3d knee_F = s.q_FT * Eigen::Vector3d(0, 0, -leg.thigh);
    const Eigen::Vector3d ankle_F =
        knee_F + s.q_FT * (Eigen::AngleAxisd(s.knee, Eigen::Vector3d::UnitY()) * leg.shank_S);
    CHECK((ankle_F - target).norm() < 1e-9);
    CHECK(s.knee > 0);
    // The knee lies in front of the hip→ankle line.
    const Eigen::Vector3d r = target.normalized();
    const Eigen::Vector3d off_line = knee_F - knee_F.dot(r) * r;
    CHECK(off_line.x() > 0);
    // The knee axis is normal to the leg plane, which holds the hip→ankle line.
    CHECK((s.q_FT * Eigen::Vector3d::UnitY()).dot(r) == Approx(0.0).margin(1e-9));
  }
  // Out of reach: clamped and flagged, leg straight.
  const LegIkSolution far = solve_leg_ik(leg, Eigen::Vector3d(0, 0, -2.0));
  CHECK_FALSE(far.reachable);
  CHECK(far.knee < 0.1);  // nearly straight
}
