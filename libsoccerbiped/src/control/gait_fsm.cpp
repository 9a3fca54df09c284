#include "soccerbiped/control/gait_fsm.hpp"

namespace soccerbiped {

GaitFsm::GaitFsm(const WalkControllerDef& def)
    : states_(def.states), start_state_(def.start_state), start_stance_(def.start_stance),
      contact_force_(def.contact_force) {}

GaitMemory GaitFsm::initial_memory() const {
  GaitMemory m;
  m.state = start_state_;
  m.stance = start_stance_;
  return m;
}

bool GaitFsm::advance(GaitMemory& m, double dt, double duration, double swing_force_z, bool wait_for_touchdown) const {
  const GaitStateDef& gs = states_[m.state];
  m.phase += dt / duration;
  m.step_time += dt;
  const bool contact_ends = gs.transition == GaitStateDef::Transition::kFootContact;
  const bool touched = contact_ends && m.phase > gs.min_phase && swing_force_z > contact_force_;
  // Waiting for a touch-down (up to 1.5 T): switching onto a foot still in
  // the air is a fall.
  const double timeout = wait_for_touchdown && contact_ends ? 1.5 : 1.0;
  return touched || m.phase >= timeout;
}

Side GaitFsm::next_stance(const GaitMemory& m) const {
  switch (states_[m.state].stance) {
    case GaitStateDef::StanceRule::kReverse: return other(m.stance);
    case GaitStateDef::StanceRule::kSame: return m.stance;
    case GaitStateDef::StanceRule::kLeft: return Side::kLeft;
    case GaitStateDef::StanceRule::kRight: return Side::kRight;
  }
  return m.stance;
}

void GaitFsm::enter_next(GaitMemory& m, Side stance, const Eigen::Vector3d& p_WCom, double heading) const {
  m.stance = stance;
  m.state = states_[m.state].next;
  m.phase = 0.0;
  m.step_time = 0.0;
  m.p_WComStart = p_WCom;
  m.heading_start = heading;
}

}  // namespace soccerbiped
