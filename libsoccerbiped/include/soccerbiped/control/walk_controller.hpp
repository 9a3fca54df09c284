#pragma once
/// @file
/// The walk controller: SIMBICON's state machine of target poses tracked by
/// PD servos, a virtual torso PD realised through the stance hip, speed and
/// heading steering, feedback error learning — and a balance strategy that
/// decides where and when the swing foot lands (balance_strategy.hpp).
///
/// Input: a CharacterState (after the last step), a WalkCommand and the walk's
/// memory. Output: one joint torque per joint [N·m], world frame, for
/// World::add_joint_torques. compute() is const: all that changes lives in the
/// WalkMemory the caller keeps.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/control/balance_strategy.hpp"
#include "soccerbiped/control/fel_channels.hpp"
#include "soccerbiped/control/gait_fsm.hpp"
#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/servo_bank.hpp"
#include "soccerbiped/control/steering.hpp"
#include "soccerbiped/control/target_pose.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/control/walk_memory.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

class WalkController {
 public:
  /// Binds `def` to `model` (joint names resolved, gains checked against `dt`
  /// [s]). Throws DataError naming the controller file if they do not fit.
  WalkController(const CharacterModel& model, WalkControllerDef def, double dt);

  /// The memory a walk starts from (sized for the character: allocates).
  WalkMemory initial_memory() const;

  /// Joint torques for the state after the last step; advances the gait in
  /// `memory` by dt. `tau_W` holds one entry per joint. No allocation.
  void compute(const CharacterState& state, const WalkCommand& command, WalkMemory& memory,
               Eigen::Vector3d* tau_W) const;

  /// What the gait is doing, for skills and runners.
  GaitStatus status(const WalkMemory& memory) const;

  /// Warnings found when binding (explicit PD gains unstable at dt, FEL left off a joint).
  const std::vector<std::string>& warnings() const { return warnings_; }
  const WalkControllerDef& def() const { return def_; }
  const LegJoints& legs() const { return legs_; }
  const ServoBank& servos() const { return servos_; }
  const BalanceStrategy& balance() const { return *balance_; }
  double dt() const { return dt_; }

 private:
  BalanceInputs balance_inputs(const CharacterState& state, const WalkCommand& command, const HeadingFrames& frames,
                               const WalkMemory& memory) const;
  /// The servos, with learned feed-forward; the mean squared tracking error.
  double track_joints(const CharacterState& state, const BalanceInputs& in, const FelTick& fel, WalkMemory& memory,
                      Eigen::Vector3d* tau_W) const;
  /// The virtual torso through the hips.
  void hold_torso(const CharacterState& state, const WalkCommand& command, const BalanceInputs& in,
                  const FelTick& fel, WalkMemory& memory, Eigen::Vector3d* tau_W) const;
  /// Phase and time; at the end of a state the step corrections and the next state.
  void advance_gait(const CharacterState& state, const WalkCommand& command, const HeadingFrames& frames,
                    double duration, WalkMemory& memory) const;
  void switch_stance(const CharacterState& state, WalkMemory& memory) const;

  CharacterModel model_;
  WalkControllerDef def_;
  double dt_;
  LegJoints legs_;
  GaitFsm gait_;
  TargetPose targets_;
  ServoBank servos_;
  FelChannels fel_;
  Steering steering_;
  std::unique_ptr<BalanceStrategy> balance_;
  std::vector<std::string> warnings_;
};

}  // namespace soccerbiped
