#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

int JointDef::dof() const {
  switch (type) {
    case JointType::kBall: return 3;
    case JointType::kUniversal: return 2;
    case JointType::kHinge: return 1;
  }
  return 0;
}

double CharacterModel::total_mass() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

int CharacterModel::internal_dof() const {
  int n = 0;
  for (const auto& j : joints) n += j.dof();
  return n;
}

int CharacterModel::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

int CharacterModel::joint_index(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int CharacterModel::parent_joint(int body) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].child == body) return static_cast<int>(i);
  return -1;
}

bool CharacterModel::has_contact_points() const {
  for (const BodyDef& b : bodies)
    if (!b.contact_points_B.empty()) return true;
  return false;
}

CharacterPose CharacterModel::zero_pose() const {
  CharacterPose pose = default_pose;
  pose.joint_coordinates.assign(joints.size(), Eigen::Vector3d::Zero());
  return pose;
}

}  // namespace soccerbiped
