#include "soccerbiped/control/pose_targets.hpp"

#include <algorithm>

namespace soccerbiped {

void PoseTargets::resize(int joints) {
  q.resize(joints);
  character_frame.resize(joints);
  strength.resize(joints);
  gain_scale.resize(joints);
  reset();
}

void PoseTargets::reset() {
  std::fill(q.begin(), q.end(), Eigen::Quaterniond::Identity());
  std::fill(character_frame.begin(), character_frame.end(), false);
  std::fill(strength.begin(), strength.end(), 1.0);
  std::fill(gain_scale.begin(), gain_scale.end(), GainScale{});
  q_root_C = Eigen::Quaterniond::Identity();
  root_strength = 1.0;
}

}  // namespace soccerbiped
