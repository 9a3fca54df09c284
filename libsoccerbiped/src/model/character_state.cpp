#include "soccerbiped/model/character_state.hpp"

#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

void CharacterState::resize_for(const CharacterModel& model) {
  bodies.resize(model.bodies.size());
  joints.resize(model.joints.size());
}

void complete_character_state(const CharacterModel& model, CharacterState* s) {
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointDef& joint = model.joints[j];
    const BodyState& p = s->bodies[joint.parent];
    const BodyState& c = s->bodies[joint.child];
    JointState& js = s->joints[j];
    js.q_PC = p.q_WB.conjugate() * c.q_WB;
    js.w_PC_P = p.q_WB.conjugate() * (c.w_WB - p.w_WB);
    js.anchor_W = p.p_WB + p.q_WB * joint.anchor_P;
  }
  Eigen::Vector3d p_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_sum = Eigen::Vector3d::Zero();
  double m_sum = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const double m = model.bodies[i].mass;
    p_sum += m * s->bodies[i].p_WB;
    v_sum += m * s->bodies[i].v_WB;
    m_sum += m;
  }
  s->p_WCom = p_sum / m_sum;
  s->v_WCom = v_sum / m_sum;
  sum_foot_forces(model, s);
}

void sum_foot_forces(const CharacterModel& model, CharacterState* s) {
  s->foot_grf_W[0].setZero();
  s->foot_grf_W[1].setZero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    if (model.bodies[i].foot == FootSide::kLeft) s->foot_grf_W[0] += s->bodies[i].contact.from_ground_W;
    if (model.bodies[i].foot == FootSide::kRight) s->foot_grf_W[1] += s->bodies[i].contact.from_ground_W;
  }
}

}  // namespace soccerbiped
