#pragma once
/// @file
/// The target pose of a gait state: per joint, the product of its components'
/// rotations, each angle(φ) from a Catmull-Rom curve, mirrored in right stance
/// where marked, plus the balance strategy's feedback where a component
/// carries one; then a skill's changes to the swing leg.

#include <array>
#include <vector>

#include "soccerbiped/control/balance_strategy.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/pose_targets.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/model/character_model.hpp"

namespace soccerbiped {

class TargetPose {
 public:
  /// Resolves every trajectory's joint (SWING_/STANCE_ per stance). Throws
  /// DataError naming the file and path of a joint the character lacks.
  TargetPose(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs);

  /// The targets of gait state `state` at the inputs' phase and stance.
  void evaluate(int state, const BalanceStrategy& balance, const BalanceInputs& in, PoseTargets* pose) const;
  /// A skill's changes to the swing hip (roll and pitch about the heading
  /// frame's axes) and knee (added, capped), and the swing servos' gain scales.
  void apply_skill(const SwingAdjust& adjust, Side swing, PoseTargets* pose) const;
  /// Multiplies the swing hip's and knee's gain scales (kp and kd) by `boost`:
  /// called after the balance strategy placed the swing, so it scales its gains too.
  void boost_swing_gains(double boost, Side swing, PoseTargets* pose) const;

 private:
  std::vector<GaitStateDef> states_;
  LegJoints legs_;
  // Per state and stance: the joint of each trajectory (-1: the root).
  std::vector<std::array<std::vector<int>, 2>> joint_of_;
};

}  // namespace soccerbiped
