#pragma once
/// @file
/// The seam of the walk where balance is decided: where and when the swing
/// foot lands. The gait FSM, the target curves, the servos, the virtual torso
/// and FEL are shared; a strategy adds its feedback to the curves, plans the
/// step's time, has the last word on the swing leg's targets and learns at
/// touch-down. The walk controller file chooses one (WalkControllerDef::balance).

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/balance_memory.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/pose_targets.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

/// The measured state as a strategy reads it this tick.
struct BalanceInputs {
  const CharacterState& state;
  const WalkCommand& command;
  Side stance = Side::kLeft;
  Side swing = Side::kRight;
  double phase = 0.0;            ///< gait state phase, clamped to [0, 1]
  bool step_start = false;       ///< the first tick of a gait state
  double step_time = 0.0;        ///< time since the gait state began [s]
  Eigen::Quaterniond q_WC;       ///< heading frame (pelvis yaw)
  Eigen::Quaterniond q_WCsw;     ///< the swing leg's frame: heading plus the turn's lead
  double heading_reference = 0.0;  ///< the heading the walk steers to (rate-limited command) [rad]
  Eigen::Vector3d p_WStanceAnkle = Eigen::Vector3d::Zero();  ///< [m], W
  Eigen::Vector3d d_C = Eigen::Vector3d::Zero();  ///< COM − stance ankle [m], heading frame
  Eigen::Vector3d v_C = Eigen::Vector3d::Zero();  ///< COM velocity [m/s], heading frame
  double v_des = 0.0;            ///< sagittal desired velocity [m/s]
  double v_lateral_ref = 0.0;    ///< coronal reference velocity (command + correction) [m/s]
};

/// A touch-down as a strategy learns from it.
struct Touchdown {
  Side old_stance = Side::kLeft;
  Side new_stance = Side::kRight;
  double heading = 0.0;            ///< the pelvis heading then [rad]
  double step_time = 0.0;          ///< how long the step took [s]
  double planned_step_time = 0.0;  ///< what it was planned to take (last tick) [s]
  Eigen::Vector3d p_WLanded = Eigen::Vector3d::Zero();    ///< the new stance ankle [m], W
  Eigen::Vector3d p_WOldStance = Eigen::Vector3d::Zero(); ///< the old stance ankle [m], W
};

class BalanceStrategy {
 public:
  virtual ~BalanceStrategy() = default;
  virtual BalanceStrategyKind kind() const = 0;

  /// The balance term added to a trajectory component that carries feedback [rad].
  virtual double feedback(const BalanceFeedbackDef& f, const BalanceInputs& in) const = 0;
  /// This step's duration [s], every tick: `scheduled` from the speed
  /// schedule, times `skill_scale` from a skill's swing change.
  virtual double step_duration(const BalanceInputs& in, double scheduled, double skill_scale,
                               BalanceMemory& memory) const = 0;
  /// The last word on the swing leg's targets (after a skill's changes).
  virtual void place_swing(const BalanceInputs& in, BalanceMemory& memory, PoseTargets* pose) const = 0;
  /// Learn from a touch-down (the stance has changed).
  virtual void touchdown(const CharacterState& state, const Touchdown& t, BalanceMemory& memory) const = 0;
  /// Whether a step that ends on contact waits for it (to 1.5 T) even without a request.
  virtual bool waits_for_touchdown() const { return false; }
};

/// The strategy `def.balance` names, bound to the legs of the character.
/// `dt` [s] is the control period.
std::unique_ptr<BalanceStrategy> make_balance_strategy(const WalkControllerDef& def, const CharacterModel& model,
                                                       const LegJoints& legs, double dt);

}  // namespace soccerbiped
