#pragma once
/// @file
/// The SIMBICON walk controller: state machine of target poses, PD servos,
/// virtual torso PD realised through the stance hip, balance feedback on the
/// swing hip and stance ankle, speed and heading steering.
///
/// Inputs: a CharacterState (after the last step). Outputs: one joint torque
/// per joint [N·m], world frame, for World::add_joint_torques. The controller
/// owns the gait phase, stance and learned feed-forward tables.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/ball_impact.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/control/feedback_error_learning.hpp"
#include "soccerbiped/model/leg_ik.hpp"
#include "soccerbiped/control/pd_servo.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"

namespace soccerbiped {

/// Changes a skill (kick, tap) makes to the current swing, on top of the
/// walking targets and their balance feedback. Angles in rad, this tick.
struct SwingAdjust {
  double hip_pitch = 0.0;   ///< added to the swing hip's sagittal target (− = flex, leg forward)
  double hip_roll = 0.0;    ///< about the heading frame's x: + moves the swing foot left (+y_C)
  double knee = 0.0;        ///< added to the swing knee target (+ = flex)
  std::optional<double> knee_max;  ///< caps the swing knee target (a snap to extension)
  std::optional<PdGains> hip_gains, knee_gains;  ///< replace the swing hip/knee gains
  /// Multiplies the step duration (0.8: a 20% faster swing); read every tick.
  double duration_scale = 1.0;
  /// Never switch stance on time alone while the swing foot is in the air (up
  /// to 1.5 T): a kick's follow-through must touch down first.
  bool wait_for_touchdown = false;
  /// Keep the torso control on the stance hip even when no foot carries load
  /// (a vigorous kick can lift the body for a moment).
  bool torso_without_load = false;
};

/// Walk targets set by a program or a higher-level skill.
struct WalkCommand {
  double speed = 0.9;     ///< forward speed [m/s]
  double heading = 0.0;   ///< direction to face and walk [rad], about world z
  /// Sideways velocity to walk with [m/s], character frame, + = left: the
  /// coronal balance feedback then regulates v_y − lateral_speed.
  double lateral_speed = 0.0;
  /// Where the swing ankle should land, relative to the stance ankle, in the
  /// (swing) character frame: x forward, y left [m]. The balance feedback still
  /// places the foot; the step's time and a learned swing-hip roll steer where
  /// it lands (FootstepDef). Set it at the step's start and keep it to touch-down.
  std::optional<Eigen::Vector2d> footstep_C;
  /// Skill changes to the current swing (empty: plain walking).
  std::optional<SwingAdjust> swing;
  /// This step's swing plays the ball (a tap or a kick): with ball-aware
  /// learning (FelDef::ball_aware) it learns in tables of its own.
  bool ball_step = false;
};

class WalkController {
 public:
  /// Binds `def` to `model` (joint names resolved, gains checked against `dt`).
  /// Throws DataError naming the controller file if they do not fit.
  WalkController(const CharacterModel& model, WalkControllerDef def, double dt);

  /// Computes joint torques for the state after the last step and advances
  /// the gait by dt. `tau_W` must hold one entry per joint. No allocation.
  void compute(const CharacterState& state, const WalkCommand& command, Eigen::Vector3d* tau_W);

  /// Warnings found when binding (e.g. explicit PD gains unstable at dt).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Gait introspection.
  Side stance() const { return stance_; }
  Side swing_side() const { return other(stance_); }
  double phase() const { return phase_; }
  int state_index() const { return state_; }
  int steps_taken() const { return steps_taken_; }
  /// Heading reference the controller steers to (rate-limited command) [rad].
  double heading_reference() const { return heading_ref_; }
  /// The desired velocity the feedback currently uses [m/s], heading frame.
  double desired_velocity() const { return v_des_; }
  /// The swing ankle target of the current step when a footstep is commanded [m], W.
  const std::optional<Eigen::Vector3d>& footstep_target_W() const { return footstep_target_W_; }
  /// The target the step that just ended aimed at (set at touch-down), if any.
  const std::optional<Eigen::Vector3d>& last_footstep_target_W() const { return last_footstep_target_W_; }
  /// Where the last touch-down put the new stance ankle [m], W.
  const Eigen::Vector3d& last_footstep_W() const { return last_footstep_W_; }
  /// Target orientation of every joint this tick (the "ghost" pose), relative to
  /// its parent, or (when character_frame_target(j)) of the child in the heading frame.
  const std::vector<Eigen::Quaterniond>& joint_targets() const { return target_; }
  bool character_frame_target(int joint) const { return character_frame_[joint]; }
  /// Joint indices of the legs, by side (0 left, 1 right).
  int hip_joint(Side s) const { return hip_[static_cast<int>(s)]; }
  int knee_joint(Side s) const { return knee_[static_cast<int>(s)]; }
  int ankle_joint(Side s) const { return ankle_[static_cast<int>(s)]; }
  const WalkControllerDef& def() const { return def_; }
  /// Mean squared orientation error of the tracked joints this tick [rad²]
  /// (every PD-tracked joint except the stance hip, whose torque is the torso's).
  double tracking_error_sq() const { return tracking_error_sq_; }
  /// The feed-forward tables (active when def().fel.enabled): save, load, freeze.
  FeedbackErrorLearner& fel() { return fel_; }
  const FeedbackErrorLearner& fel() const { return fel_; }

 private:
  struct Component;
  struct Trajectory;
  struct BoundState;

  void bind(const CharacterModel& model);
  void switch_stance(const CharacterState& state);
  /// At a touch-down: the landing lead, contact-time ratio and footstep biases.
  void learn_landing(const CharacterState& state, Side old_stance);
  double schedule_duration_scale(double speed) const;
  double schedule_v_des(double speed) const;

  CharacterModel model_;
  WalkControllerDef def_;
  double dt_;
  std::vector<std::string> warnings_;

  // Resolved per state and stance: joint index of each trajectory (-1: root).
  std::vector<std::array<std::vector<int>, 2>> joint_of_;
  std::array<int, 2> hip_{-1, -1}, knee_{-1, -1}, ankle_{-1, -1};  // by side
  std::array<LegGeometry, 2> leg_;
  std::vector<int> root_children_;      // joints whose parent is the root
  std::vector<Eigen::Vector3d> pivot_inertia_C_;  // per joint: child inertia about the pivot, child axes
  std::vector<bool> character_frame_;   // per joint, this tick
  std::vector<Eigen::Quaterniond> target_;  // per joint, this tick
  std::vector<double> strength_;
  std::vector<int> mirror_joint_;       // per joint: the same joint on the other side
  std::array<std::vector<bool>, 2> stance_leg_;  // by side: joints of that leg
  FeedbackErrorLearner fel_;
  std::vector<bool> fel_may_learn_;     // per joint: stiff enough for its load (FelDef::min_gravity_ratio)
  int fel_impact_base_ = 0;             // ball-aware: first impact channel, after the plain and ball-step tables
  BallImpactTracker impact_;            // the last foot–ball contact (ball-aware learning)
  double tracking_error_sq_ = 0.0;

  Side stance_ = Side::kLeft;
  int state_ = 0;
  double phase_ = 0.0;
  int steps_taken_ = 0;
  double heading_ref_ = 0.0;
  bool heading_initialised_ = false;
  double v_des_ = 0.0;
  double speed_correction_ = 0.0;
  double lateral_correction_ = 0.0;
  double last_step_lateral_ = 0.0;
  double step_time_ = 0.0;
  Eigen::Vector3d step_start_com_W_ = Eigen::Vector3d::Zero();
  double step_start_heading_ = 0.0;
  Eigen::Vector3d last_footstep_W_ = Eigen::Vector3d::Zero();
  // Commanded footsteps (FootstepDef).
  double footstep_time_scale_ = 1.0;   // this step's time scale
  double planned_step_time_ = 0.0;     // this step's planned duration [s]
  double contact_time_ratio_ = 0.9;    // touch-down time over planned duration, learned
  std::array<double, 2> landing_lead_{0.15, 0.15};  // by side: ankle ahead of the COM at touch-down [m]
  double footstep_length_bias_ = 0.0;  // [m]
  double predicted_step_length_ = 0.0;  // by the timing model, at the step's start [m]
  double footstep_width_bias_ = 0.0;   // outward [m]
  std::optional<Eigen::Vector3d> footstep_target_W_, last_footstep_target_W_;
};

}  // namespace soccerbiped
