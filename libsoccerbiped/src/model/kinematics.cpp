#include "soccerbiped/model/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace soccerbiped {

Eigen::Quaterniond joint_rotation(const JointDef& joint, const Eigen::Vector3d& c) {
  using Eigen::AngleAxisd;
  switch (joint.type) {
    case JointType::kHinge:
      return Eigen::Quaterniond(AngleAxisd(c.x(), joint.axes[0]));
    case JointType::kUniversal:
      return Eigen::Quaterniond(AngleAxisd(c.x(), joint.axes[0]) * AngleAxisd(c.y(), joint.axes[1]));
    case JointType::kBall: {
      const double angle = c.norm();
      if (angle < 1e-300) return Eigen::Quaterniond::Identity();
      return Eigen::Quaterniond(AngleAxisd(angle, c / angle));
    }
  }
  return Eigen::Quaterniond::Identity();
}

double y_hinge_angle(const Eigen::Quaterniond& q_PC) { return 2.0 * std::atan2(q_PC.y(), q_PC.w()); }

Eigen::Vector3d joint_angles(const JointDef& joint, const Eigen::Quaterniond& q_PC) {
  // Express R_PC in the basis (a0, a1, a2); it is then Rx(θ0)·Ry(θ1)·Rz(θ2).
  Eigen::Matrix3d basis;
  basis << joint.axes[0], joint.axes[1], joint.axes[2];
  const Eigen::Matrix3d r = basis.transpose() * q_PC.toRotationMatrix() * basis;
  const double s1 = std::clamp(r(0, 2), -1.0, 1.0);
  return {std::atan2(-r(1, 2), r(2, 2)), std::asin(s1), std::atan2(-r(0, 1), r(0, 0))};
}

std::vector<BodyPose> forward_kinematics(const CharacterModel& model, const CharacterPose& pose) {
  std::vector<BodyPose> out(model.bodies.size());
  out[model.root].p_WB = pose.p_WR;
  out[model.root].q_WB = pose.q_WR.normalized();
  // Joints are ordered parent-first (validated at load), so one pass suffices.
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointDef& joint = model.joints[j];
    const Eigen::Vector3d c = j < pose.joint_coordinates.size() ? pose.joint_coordinates[j]
                                                                 : Eigen::Vector3d::Zero();
    const BodyPose& parent = out[joint.parent];
    BodyPose& child = out[joint.child];
    child.q_WB = (parent.q_WB * joint_rotation(joint, c)).normalized();
    const Eigen::Vector3d anchor_W = parent.p_WB + parent.q_WB * joint.anchor_P;
    child.p_WB = anchor_W - child.q_WB * joint.anchor_C;
  }
  return out;
}

Eigen::Vector3d center_of_mass(const CharacterModel& model, const std::vector<BodyPose>& poses) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) sum += model.bodies[i].mass * poses[i].p_WB;
  return sum / model.total_mass();
}

double gravity_stiffness(const CharacterModel& model, int joint, double g) {
  const std::vector<BodyPose> poses = forward_kinematics(model, model.zero_pose());
  const JointDef& jd = model.joints.at(static_cast<std::size_t>(joint));
  // Joints are ordered parents first, so one pass collects the subtree.
  std::vector<bool> carried(model.bodies.size(), false);
  carried[jd.child] = true;
  for (const JointDef& other : model.joints)
    if (carried[other.parent]) carried[other.child] = true;
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    if (!carried[i]) continue;
    mass += model.bodies[i].mass;
    moment += model.bodies[i].mass * poses[i].p_WB;
  }
  const BodyPose& parent = poses[jd.parent];
  const Eigen::Vector3d anchor_W = parent.p_WB + parent.q_WB * jd.anchor_P;
  const double height = moment.z() / mass - anchor_W.z();
  return height > 0.0 ? mass * g * height : 0.0;
}

}  // namespace soccerbiped
