#include "soccerbiped/control/pose_targets.hpp"

#include <algorithm>

namespace soccerbiped {

void PoseTargets::resize(int joints) {
  q.resize(joints);
  character_frame.resize(joints);
  strength.resize(joints);
  gain_scale.resize(joints);
  w_des_W.resize(joints);
  tau_ff_W.resize(joints);
  reset();
}

void PoseTargets::reset() {
  std::fill(q.begin(), q.end(), Eigen::Quaterniond::Identity());
  std::fill(character_frame.begin(), character_frame.end(), false);
  std::fill(strength.begin(), strength.end(), 1.0);
  std::fill(gain_scale.begin(), gain_scale.end(), GainScale{});
  std::fill(w_des_W.begin(), w_des_W.end(), Eigen::Vector3d::Zero());
  std::fill(tau_ff_W.begin(), tau_ff_W.end(), Eigen::Vector3d::Zero());
  q_root_C = Eigen::Quaterniond::Identity();
  root_strength = 1.0;
}

}  // namespace soccerbiped
