#include "state_builder.hpp"

#include "soccerbiped/model/kinematics.hpp"

namespace soccerbiped::testing {

StateBuilder::StateBuilder(const CharacterModel& model) : model_(&model) {
  state_.resize_for(model);
  pose(model.default_pose);
}

StateBuilder& StateBuilder::pose(const CharacterPose& pose) {
  const std::vector<BodyPose> poses = forward_kinematics(*model_, pose);
  for (std::size_t b = 0; b < poses.size(); ++b) {
    state_.bodies[b].p_WB = poses[b].p_WB;
    state_.bodies[b].q_WB = poses[b].q_WB;
  }
  complete_character_state(*model_, &state_);
  return *this;
}

StateBuilder& StateBuilder::shift(const Eigen::Vector3d& dp_W) {
  for (BodyState& b : state_.bodies) b.p_WB += dp_W;
  complete_character_state(*model_, &state_);
  return *this;
}

StateBuilder& StateBuilder::com_at(const Eigen::Vector3d& p_WCom) { return shift(p_WCom - state_.p_WCom); }

StateBuilder& StateBuilder::velocity(const Eigen::Vector3d& v_W) {
  for (BodyState& b : state_.bodies) b.v_WB = v_W;
  complete_character_state(*model_, &state_);
  return *this;
}

StateBuilder& StateBuilder::foot_force(Side side, double f_z) {
  const FootSide foot = side == Side::kLeft ? FootSide::kLeft : FootSide::kRight;
  for (std::size_t b = 0; b < model_->bodies.size(); ++b) {
    if (model_->bodies[b].foot != foot) continue;
    const int j = model_->parent_joint(static_cast<int>(b));
    // The foot itself, not its toes (whose parent is the foot).
    if (j >= 0 && model_->bodies[model_->joints[j].parent].foot == foot) continue;
    state_.bodies[b].contact.clear();
    state_.bodies[b].contact.add(ContactPartner::kGround, Eigen::Vector3d(0.0, 0.0, f_z), f_z > 0.0);
  }
  complete_character_state(*model_, &state_);
  return *this;
}

StateBuilder& StateBuilder::time(double t) {
  state_.time = t;
  return *this;
}

CharacterState StateBuilder::build() const { return state_; }

}  // namespace soccerbiped::testing
