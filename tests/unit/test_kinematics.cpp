// Joint coordinate maps, forward kinematics and derived snapshot quantities.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/model/kinematics.hpp"

using namespace soccerbiped;

TEST_CASE("joint coordinates round-trip through rotations on every joint type") {
  const CharacterModel& m = default_character();
  const Eigen::Vector3d c(0.3, -0.2, 0.15);
  for (const JointDef& j : m.joints) {
    Eigen::Vector3d coords = Eigen::Vector3d::Zero();
    for (int k = 0; k < j.dof(); ++k) coords[k] = c[k];
    const Eigen::Quaterniond q = joint_rotation(j, coords);
    const Eigen::Vector3d angles = joint_angles(j, q);
    if (j.type == JointType::kBall) {
      // Ball coordinates are a rotation vector; compare the rotations instead.
      const Eigen::Quaterniond back(Eigen::AngleAxisd(angles[0], j.axes[0]) *
                                    Eigen::AngleAxisd(angles[1], j.axes[1]) *
                                    Eigen::AngleAxisd(angles[2], j.axes[2]));
      CHECK(back.angularDistance(q) < 1e-12);
    } else {
      for (int k = 0; k < 3; ++k) CHECK(angles[k] == Approx(coords[k]).margin(1e-12));
    }
  }
}

TEST_CASE("a positive hinge coordinate is a right-handed rotation about its axis") {
  const CharacterModel& m = default_character();
  const JointDef& knee = m.joints[m.joint_index("lKnee")];
  CHECK(knee.axes[0].isApprox(Eigen::Vector3d::UnitY()));
  // Knee flexion (positive) swings the shank's downward axis backward (−x).
  const Eigen::Vector3d down = joint_rotation(knee, Eigen::Vector3d(0.5, 0, 0)) * -Eigen::Vector3d::UnitZ();
  CHECK(down.x() < -0.4);
}

TEST_CASE("the y hinge angle reads back a knee's coordinate, bent either way, and the sign of the quaternion does not matter") {
  const CharacterModel& m = default_character();
  const JointDef& knee = m.joints[m.joint_index("lKnee")];
  for (double angle : {-0.4, 0.0, 0.3, 1.2, 2.5}) {
    const Eigen::Quaterniond q = joint_rotation(knee, Eigen::Vector3d(angle, 0, 0));
    CHECK(y_hinge_angle(q) == Approx(angle).margin(1e-12));
    const Eigen::Quaterniond flipped(-q.w(), -q.x(), -q.y(), -q.z());  // the same rotation
    CHECK(std::remainder(y_hinge_angle(flipped) - angle, 2.0 * M_PI) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("zero-pose geometry matches bipV2 mapped to z up") {
  const CharacterModel& m = default_character();
  CharacterPose pose = m.zero_pose();
  pose.p_WR = Eigen::Vector3d(0, 0, 1.035);
  const auto poses = forward_kinematics(m, pose);
  auto p = [&](const char* name) { return poses[m.body_index(name)].p_WB; };
  // Joint heights from bipV2: hips 0.985, knees 0.515, ankles 0.055.
  const JointDef& hip = m.joints[m.joint_index("lHip")];
  CHECK((p("pelvis") + hip.anchor_P).z() == Approx(0.985));
  CHECK(p("lLowerLeg").z() + m.joints[m.joint_index("lKnee")].anchor_C.z() == Approx(0.515));
  CHECK(p("lFoot").z() + m.joints[m.joint_index("lAnkle")].anchor_C.z() == Approx(0.055));
  CHECK(p("lUpperLeg").y() == Approx(0.1));
  CHECK(p("rUpperLeg").y() == Approx(-0.1));
  // The toe sphere's bottom touches z = 0 in this placement.
  CHECK(p("lToes").z() - 0.005 - 0.01 == Approx(0.0).margin(1e-12));
}

TEST_CASE("the snapshot derives joint states and COM from body states") {
  const CharacterModel& m = default_character();
  const CharacterPose pose = m.default_pose;
  const auto poses = forward_kinematics(m, pose);
  CharacterState s;
  s.resize_for(m);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    s.bodies[i].p_WB = poses[i].p_WB;
    s.bodies[i].q_WB = poses[i].q_WB;
    s.bodies[i].v_WB = Eigen::Vector3d(0.5, 0, 0);
  }
  s.bodies[m.body_index("lFoot")].contact.from_ground_W = Eigen::Vector3d(1, 2, 300);
  s.bodies[m.body_index("lToes")].contact.from_ground_W = Eigen::Vector3d(0, 0, 50);
  complete_character_state(m, &s);
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const Eigen::Quaterniond expect = joint_rotation(m.joints[j], pose.joint_coordinates[j]);
    CHECK(s.joints[j].q_PC.angularDistance(expect) < 1e-12);
    CHECK(s.joints[j].w_PC_P.norm() < 1e-12);
  }
  CHECK((s.p_WCom - center_of_mass(m, poses)).norm() < 1e-12);
  CHECK(s.v_WCom.isApprox(Eigen::Vector3d(0.5, 0, 0)));
  CHECK(s.foot_grf_W[0].isApprox(Eigen::Vector3d(1, 2, 350)));
  CHECK(s.foot_grf_W[1].isZero());
}

TEST_CASE("gravity stiffness is m·g·h of the load a joint holds up, zero for a hanging one") {
  const CharacterModel& m = default_character();
  const auto poses = forward_kinematics(m, m.zero_pose());
  // Worked out by hand from the model: torso, head and both arms over the spine.
  const JointDef& spine = m.joints[m.joint_index("pelvis_torso")];
  double mass = 0.0, moment_z = 0.0;
  for (const char* b : {"torso", "head", "lUpperArm", "lLowerArm", "rUpperArm", "rLowerArm"}) {
    mass += m.bodies[m.body_index(b)].mass;
    moment_z += m.bodies[m.body_index(b)].mass * poses[m.body_index(b)].p_WB.z();
  }
  const double anchor_z = (poses[spine.parent].p_WB + spine.anchor_P).z();
  const double expected = mass * 9.8 * (moment_z / mass - anchor_z);
  CHECK(mass == Approx(51.343).margin(1e-3));
  CHECK(expected == Approx(142.4).margin(1.0));
  CHECK(gravity_stiffness(m, m.joint_index("pelvis_torso"), 9.8) == Approx(expected).epsilon(1e-12));
  // The head alone: 7.521 kg, 0.16 m above its joint.
  CHECK(gravity_stiffness(m, m.joint_index("torso_head"), 9.8) == Approx(7.521 * 9.8 * 0.16).epsilon(1e-9));
  // A leg hangs below its hip.
  CHECK(gravity_stiffness(m, m.joint_index("lHip"), 9.8) == 0.0);
}
