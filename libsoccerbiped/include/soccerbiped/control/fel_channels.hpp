#pragma once
/// @file
/// Feedback error learning as the walk uses it: which servos learn, in which
/// table (per context, gait state and joint role, in left-stance form so both
/// legs share one), and the ball-aware impact tables.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/ball_impact.hpp"
#include "soccerbiped/control/feedback_error_learning.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

/// The learned tables and the impact under way (part of WalkMemory).
struct FelMemory {
  FeedbackErrorLearner learner;
  BallImpactTracker impact;
};

/// What this tick's learning depends on.
struct FelTick {
  int state = 0;                 ///< gait state
  Side stance = Side::kLeft;
  double phase = 0.0;            ///< [0, 1]
  int context = 0;               ///< 0 plain, 1 a ball step (ball-aware)
  Eigen::Quaterniond q_WC;       ///< heading frame the tables are kept in
  bool steady = false;           ///< heading near its command: learning allowed
  bool swing_foot_airborne = false;
  bool in_impact = false;        ///< within an impact's window (ball-aware)
  double impulse = 0.0;          ///< of that impact [N·s]
  double impact_phase = 0.0;     ///< time since it began over the window [1]
};

class FelChannels {
 public:
  FelChannels(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs);

  bool enabled() const { return def_.enabled; }
  /// Empty tables of the right shape (or none, when learning is off).
  FelMemory initial_memory() const;
  /// This tick's context; feeds the ball-aware impact tracker with the last step (`dt` [s]).
  FelTick begin_tick(const CharacterState& state, const WalkCommand& command, int gait_state, Side stance,
                     double phase, double heading, const Eigen::Quaterniond& q_WC, double dt, FelMemory& memory) const;
  /// Whether joint j's servo learns in `stance` (stiff enough, not the stance
  /// leg, and the swing leg only with FelDef::learn_swing_leg).
  bool learns(int joint, Side stance) const;
  /// Adds the learned torque to `tau_W` (a joint's, or the virtual torso's for
  /// joint == joint count) and learns from it.
  void apply(int joint, const FelTick& tick, FelMemory& memory, Eigen::Vector3d* tau_W) const;
  /// Channel of joint j (or the torso) in this tick's table.
  int channel(int joint, const FelTick& tick) const;

  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  int role(int joint, Side stance) const;

  FelDef def_;
  int joints_ = 0;
  int states_ = 0;
  double contact_force_ = 20.0;   // swing foot force that counts as a touch-down [N]
  int impact_base_ = 0;           // first impact channel, after the plain and ball-step tables
  LegJoints legs_;
  std::vector<int> mirror_joint_;  // per joint: the same joint on the other side
  std::vector<bool> may_learn_;    // per joint: stiff enough for its load (FelDef::min_gravity_ratio)
  std::vector<std::string> warnings_;
};

}  // namespace soccerbiped
