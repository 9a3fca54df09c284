#include "soccerbiped/control/target_pose.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/kinematics.hpp"

namespace soccerbiped {
namespace {

// The joint a SWING_/STANCE_ name means in a stance, or the name itself.
std::string resolve_joint_name(const std::string& name, Side stance) {
  const char* stance_prefix = stance == Side::kLeft ? "l" : "r";
  const char* swing_prefix = stance == Side::kLeft ? "r" : "l";
  if (name.rfind("SWING_", 0) == 0) return swing_prefix + name.substr(6);
  if (name.rfind("STANCE_", 0) == 0) return stance_prefix + name.substr(7);
  return name;
}

}  // namespace

TargetPose::TargetPose(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs)
    : states_(def.states), legs_(legs) {
  joint_of_.resize(states_.size());
  for (std::size_t s = 0; s < states_.size(); ++s) {
    for (int side = 0; side < 2; ++side) {
      auto& out = joint_of_[s][side];
      for (std::size_t t = 0; t < states_[s].trajectories.size(); ++t) {
        const std::string& name = states_[s].trajectories[t].joint;
        if (name == "root") {
          out.push_back(-1);
          continue;
        }
        const std::string resolved = resolve_joint_name(name, static_cast<Side>(side));
        const int j = model.joint_index(resolved);
        if (j < 0)
          throw DataError(def.source, fmt::format("/states/{}/trajectories/{}/joint", s, t),
                          fmt::format("'{}' names joint '{}', which character '{}' lacks", name, resolved,
                                      model.name));
        out.push_back(j);
      }
    }
  }
}

void TargetPose::evaluate(int state, const BalanceStrategy& balance, const BalanceInputs& in,
                          PoseTargets* pose) const {
  const GaitStateDef& gs = states_[state];
  const int st = index_of(in.stance);
  pose->reset();
  for (std::size_t t = 0; t < gs.trajectories.size(); ++t) {
    const TrajectoryDef& traj = gs.trajectories[t];
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (const ComponentDef& c : traj.components) {
      double angle = c.angle.evaluate(in.phase);
      if (c.mirror && in.stance == Side::kRight) angle = -angle;
      if (c.feedback.plane != BalanceFeedbackDef::Plane::kNone) angle += balance.feedback(c.feedback, in);
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, c.axis));
    }
    const double strength = traj.strength.empty() ? 1.0 : traj.strength.evaluate(in.phase);
    const int j = joint_of_[state][st][t];
    if (j < 0) {
      pose->q_root_C = q;
      pose->root_strength = strength;
    } else {
      pose->q[j] = q;
      pose->character_frame[j] = traj.frame == TrajectoryDef::Frame::kCharacter;
      pose->strength[j] = strength;
    }
  }
}

void TargetPose::apply_skill(const SwingAdjust& a, Side swing, PoseTargets* pose) const {
  Eigen::Quaterniond& hip = pose->q[legs_.hip_of(swing)];
  // About the heading frame's axes (the target is in that frame): a roll
  // applied after the flexion would twist a raised leg instead of moving its foot sideways.
  hip = Eigen::Quaterniond(Eigen::AngleAxisd(a.hip_roll, Eigen::Vector3d::UnitX())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(a.hip_pitch, Eigen::Vector3d::UnitY())) * hip;
  Eigen::Quaterniond& knee = pose->q[legs_.knee_of(swing)];
  double knee_angle = y_hinge_angle(knee) + a.knee;
  if (a.knee_max) knee_angle = std::min(knee_angle, *a.knee_max);
  knee = Eigen::Quaterniond(Eigen::AngleAxisd(knee_angle, Eigen::Vector3d::UnitY()));
  if (a.hip_gain_scale) pose->gain_scale[legs_.hip_of(swing)] = *a.hip_gain_scale;
  if (a.knee_gain_scale) pose->gain_scale[legs_.knee_of(swing)] = *a.knee_gain_scale;
}

void TargetPose::boost_swing_gains(double boost, Side swing, PoseTargets* pose) const {
  for (const int j : {legs_.hip_of(swing), legs_.knee_of(swing)}) {
    pose->gain_scale[j].kp *= boost;
    pose->gain_scale[j].kd *= boost;
  }
}

}  // namespace soccerbiped
