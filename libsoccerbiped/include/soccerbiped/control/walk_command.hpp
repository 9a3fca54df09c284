#pragma once
/// @file
/// What a program or a skill asks of the walk each tick: speed, heading,
/// sideways speed, a footstep, and changes to the current swing.

#include <optional>

#include <Eigen/Core>

namespace soccerbiped {

/// Multiplies a servo's gains (1: the walk's own; 2: twice as stiff).
struct GainScale {
  double kp = 1.0;  ///< on kp [1]
  double kd = 1.0;  ///< on kd [1]
};

/// Changes a skill (kick, tap) makes to the current swing, on top of the
/// walking targets and their balance feedback. Angles in rad, this tick.
struct SwingAdjust {
  double hip_pitch = 0.0;   ///< added to the swing hip's sagittal target (− = flex, leg forward)
  double hip_roll = 0.0;    ///< about the heading frame's x: + moves the swing foot left (+y_C)
  double knee = 0.0;        ///< added to the swing knee target (+ = flex)
  std::optional<double> knee_max;  ///< caps the swing knee target (a snap to extension)
  /// Scale the swing hip's / knee's gains (relative to the walk's, so a
  /// low-gain walk kicks with low gains too).
  std::optional<GainScale> hip_gain_scale, knee_gain_scale;
  /// Multiplies the step duration (0.8: a 20% faster swing); read every tick.
  double duration_scale = 1.0;
  /// Never switch stance on time alone while the swing foot is in the air (up
  /// to 1.5 T): a kick's follow-through must touch down first.
  bool wait_for_touchdown = false;
  /// Keep the torso control on the stance hip even when no foot carries load
  /// (a vigorous kick can lift the body for a moment).
  bool torso_without_load = false;
};

/// A footstep in the world: where the swing ankle should land and how the foot
/// should be turned, and optionally how long the step should take.
struct FootstepTarget {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< the ankle's landing point [m], W (on the ground)
  double yaw = 0.0;                               ///< the landing foot's heading [rad], about W z
  std::optional<double> duration;                 ///< the step's time [s]; empty: the walk's choice
};

/// A touch of the swing foot on its way (a ball touch): the toe passes a point
/// with a velocity, then the foot lands where the walk plans it.
struct SwingTouch {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< the point the toe (its body's centre) passes [m], W
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< its velocity there [m/s], W
  /// When, from the step's start [s]; empty: the walk's choice (a share of the step).
  std::optional<double> time;
  /// A strike's wind-up (a kick): the ankle first goes to wind_up_W [m], W,
  /// arriving there at rest wind_up_time [s] after the step's start, while
  /// the stance foot takes the weight; from there it accelerates to the
  /// touch's velocity without swinging back again.
  std::optional<Eigen::Vector3d> wind_up_W;
  double wind_up_time = 0.0;
};

/// Walk targets set by a program or a higher-level skill.
struct WalkCommand {
  double speed = 0.9;     ///< forward speed [m/s]
  double heading = 0.0;   ///< direction to face and walk [rad], about world z
  /// Sideways velocity to walk with [m/s], character frame, + = left: the
  /// coronal balance feedback then regulates v_y − lateral_speed.
  double lateral_speed = 0.0;
  /// Where the swing ankle should land, relative to the stance ankle, in the
  /// (swing) character frame: x forward, y left [m]. How the walk gets there is
  /// its balance strategy's business (SimbiconBalance: the step's time and a
  /// learned swing-hip roll). Set it at the step's start and keep it to touch-down.
  std::optional<Eigen::Vector2d> footstep_C;
  /// The same request fixed in the world, with the foot's yaw (the footstep
  /// walk, CapturePointBalance, follows it and prefers it to footstep_C; it
  /// may change at any tick). The landing point moves from it only as far as
  /// balance needs and the walk file's step bounds allow.
  std::optional<FootstepTarget> footstep_W;
  /// The step after footstep_W, if known (a preview of the plan): the
  /// footstep walk sets the sideways DCM offset at touch-down for its width;
  /// without it, it assumes the next step is as wide as this one.
  std::optional<FootstepTarget> next_footstep_W;
  /// A touch for the current swing (the footstep walk; it is held for the step).
  std::optional<SwingTouch> swing_touch;
  /// Skill changes to the current swing (empty: plain walking).
  std::optional<SwingAdjust> swing;
  /// Multiplies the swing hip's and knee's gains [1] on top of whatever the
  /// balance strategy set them to (the seed's short boost after a touch: a
  /// low-gain swing the ball pushed back still lands where it was sent).
  double swing_gain_boost = 1.0;
  /// This step's swing plays the ball (a tap or a kick): with ball-aware
  /// learning (FelDef::ball_aware) it learns in tables of their own.
  bool ball_step = false;
};

}  // namespace soccerbiped
