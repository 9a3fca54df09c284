#include "test_models.hpp"

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/kinematics.hpp"

namespace soccerbiped::testing {

CharacterModel two_body_hinge_model() {
  return parse_character(R"({
    "schema": "soccerbiped.character/1", "name": "hinge2",
    "bodies": [
      {"name": "a", "mass": 3.0, "inertia": [0.3, 0.2, 0.4],
       "shapes": [{"type": "box", "min": [-0.2, -0.1, -0.1], "max": [0.2, 0.1, 0.1]}]},
      {"name": "b", "mass": 1.0, "inertia": [0.05, 0.1, 0.08],
       "shapes": [{"type": "sphere", "center": [0.0, 0.0, 0.0], "radius": 0.05}]}
    ],
    "joints": [
      {"name": "h", "type": "hinge", "parent": "a", "child": "b",
       "anchor_in_parent": [0, 0, 0], "anchor_in_child": [0, 0, 0],
       "axes": [[0, 1, 0]], "limits": [[-100, 100]], "torque_limit": [100]}
    ],
    "default_pose": {"root_position": [0, 0, 1]}
  })", "hinge2.json");
}

CharacterModel single_body_model() {
  return parse_character(R"({
    "schema": "soccerbiped.character/1", "name": "box",
    "bodies": [{"name": "box", "mass": 2.0, "inertia": [0.02, 0.03, 0.04],
                "shapes": [{"type": "box", "min": [-0.1, -0.1, -0.1], "max": [0.1, 0.1, 0.1]}]}],
    "joints": [],
    "default_pose": {"root_position": [0, 0, 5]}
  })", "box.json");
}

CharacterPose mid_range_pose(const CharacterModel& model) {
  CharacterPose pose = model.zero_pose();
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointDef& joint = model.joints[j];
    if (joint.type == JointType::kBall) continue;
    for (int k = 0; k < joint.dof(); ++k)
      pose.joint_coordinates[j][k] = 0.5 * (joint.lower[k] + joint.upper[k]);
  }
  return pose;
}

std::vector<PdGains> holding_gains(const CharacterModel& model) {
  std::vector<PdGains> gains(model.joints.size(), PdGains{300.0, 30.0});
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const std::string& child = model.bodies[model.joints[j].child].name;
    const std::string& name = model.joints[j].name;
    // A statue must out-stiff gravity: 90 kg at 0.9 m tips with m·g·h ≈ 800 N·m/rad.
    if (name == "pelvis_torso" || name.find("Hip") != std::string::npos ||
        name.find("Knee") != std::string::npos)
      gains[j] = {1000.0, 100.0};
    if (child.find("Foot") != std::string::npos) gains[j] = {1500.0, 4.0};
    if (child.find("Toes") != std::string::npos) gains[j] = {10.0, 1.0};
  }
  return gains;
}

Eigen::Vector3d hold_pd_torque(const PdGains& gains, const Eigen::Quaterniond& q_PC, const Eigen::Vector3d& w_PC_P,
                               const Eigen::Quaterniond& q_PC_des) {
  return gains.kp * rotation_error(q_PC, q_PC_des) - gains.kd * w_PC_P;
}

void hold_pose_torques(const CharacterModel& model, const CharacterState& state,
                       const CharacterPose& target, const std::vector<PdGains>& gains,
                       std::vector<Eigen::Vector3d>* tau_W) {
  tau_W->resize(model.joints.size());
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointDef& joint = model.joints[j];
    const Eigen::Quaterniond q_des = joint_rotation(joint, target.joint_coordinates[j]);
    const Eigen::Vector3d tau_P =
        hold_pd_torque(gains[j], state.joints[j].q_PC, state.joints[j].w_PC_P, q_des);
    (*tau_W)[j] = state.bodies[joint.parent].q_WB * tau_P;
  }
}

}  // namespace soccerbiped::testing
