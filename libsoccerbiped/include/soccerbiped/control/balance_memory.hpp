#pragma once
/// @file
/// What the balance strategies remember between ticks (part of WalkMemory).

#include <array>
#include <optional>

#include <Eigen/Core>

#include "soccerbiped/control/swing_trajectory.hpp"

namespace soccerbiped {

/// SimbiconBalance's footstep timing: learned from every step, so the first
/// request finds them ready.
struct SimbiconFootstepMemory {
  double time_scale = 1.0;             ///< this step's time scale [1]
  double contact_time_ratio = 0.9;     ///< touch-down time over planned duration, learned [1]
  std::array<double, 2> landing_lead{0.15, 0.15};  ///< by side: ankle ahead of the COM at touch-down [m]
  double length_bias = 0.0;            ///< the timing model's length error, low-passed [m]
  double predicted_step_length = 0.0;  ///< by the timing model, at the step's start [m]
  double width_bias = 0.0;             ///< outward swing-hip roll, as a lateral distance [m]
};

/// CapturePointBalance's plan of the step under way.
struct CapturePointMemory {
  PathState swing;                     ///< the swing ankle's path now, W
  double step_duration = 0.5;          ///< T as planned this tick [s]
  Eigen::Vector3d landing_W = Eigen::Vector3d::Zero();  ///< where the swing ankle will land [m], W
  double landing_yaw = 0.0;            ///< the landing foot's yaw [rad]
  Eigen::Vector2d dcm_W = Eigen::Vector2d::Zero();      ///< ξ this tick [m]
  Eigen::Vector2d offset_S = Eigen::Vector2d::Zero();      ///< DCM offset b at touch-down as planned now [m], S
  Eigen::Vector2d offset_nominal_S = Eigen::Vector2d::Zero();  ///< the b it aims at [m], S
  Eigen::Vector2d nominal_error_S = Eigen::Vector2d::Zero();   ///< b − b_nom the nominal step and time would leave [m], S
  Eigen::Vector2d cop_offset_S = Eigen::Vector2d::Zero();  ///< the stance CoP's shift from nominal [m], S
  double torso_roll = 0.0;             ///< [rad]
  std::optional<double> stance_knee_start;  ///< the stance knee's angle as the step began [rad]
  double free_step_length = 0.0;       ///< the free walk's last planned step [m]
  // The step asked for, fixed in the world as the step begins (or as the request changes).
  Eigen::Vector2d request_W = Eigen::Vector2d::Zero();  ///< the swing ankle's target [m], W
  double request_yaw = 0.0;            ///< of the landing foot, and of the frame the request was given in [rad]
  bool requested = false;              ///< a command's footstep (else the free walk's)
  Eigen::Vector2d request_C = Eigen::Vector2d::Zero();  ///< the command's footstep it came from [m]
  double following_length = 0.0;       ///< the step after it [m]
  double following_width = 0.2;        ///< the step after it, sideways [m]
  /// How far the step after it turns the foot [rad]; empty: not known (taken as straight).
  std::optional<double> following_turn;
  /// The pendulum's error on this character, as the offset of the centre of
  /// pressure that acts from the one the ankle commands, learned per stance
  /// side from each step's touch-down DCM against the LIP's prediction [m], S.
  std::array<Eigen::Vector2d, 2> cop_bias_S{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  // What the prediction of this step's touch-down DCM needs (S of this stance, relative to u₀).
  Eigen::Vector2d step_start_dcm_S = Eigen::Vector2d::Zero();  ///< ξ − u₀ at the step's start [m]
  Eigen::Vector2d cop_integral_S = Eigen::Vector2d::Zero();    ///< ∫ω·e^{−ωs}·(p(s) − u₀) ds [m]
  Eigen::Vector2d u0_W = Eigen::Vector2d::Zero();              ///< this stance's nominal CoP [m], W
  double stance_yaw = 0.0;                                     ///< [rad]
  double step_start_speed = 0.0;                               ///< forward COM speed as the step began [m/s]
  // The touch-down's loss of DCM (the leg's collision with the ground), learned
  // from each touch-down: along the step impact_gain·(L − L₀)₊, and sideways
  // impact_lateral toward the old stance foot [m].
  double impact_gain = 0.0;
  double impact_lateral = 0.0;
  bool impact_pending = false;                                 ///< a touch-down to learn from
  Eigen::Vector2d impact_plan_S = Eigen::Vector2d::Zero();      ///< the offset planned for it [m], S
  double impact_length = 0.0;                                  ///< its step length [m]
  double impact_inward = 0.0;                                  ///< ±1: toward the old stance foot
  bool started = false;                ///< a step has been planned since the walk began
  // A swing touch under way (WalkCommand::swing_touch), fixed for the step.
  bool touch_active = false;
  Eigen::Vector3d touch_ankle_W = Eigen::Vector3d::Zero();  ///< where the ankle is as the toe passes the point [m]
  Eigen::Vector3d touch_v_W = Eigen::Vector3d::Zero();      ///< [m/s]
  double touch_time = 0.0;                                  ///< from the step's start [s]
  double touch_landing_time = 0.0;                          ///< the foot is over the landing then, from the step's start [s]
  std::optional<Eigen::Vector3d> touch_wind_up_W;           ///< a strike's wind-up point [m], W
  double touch_wind_up_time = 0.0;                          ///< reached then, from the step's start [s]
};

struct BalanceMemory {
  /// This step's requested landing point for the swing ankle [m], W (set every tick).
  std::optional<Eigen::Vector3d> footstep_target_W;
  /// The request of the step that just ended (set at touch-down).
  std::optional<Eigen::Vector3d> last_footstep_target_W;
  SimbiconFootstepMemory simbicon;
  CapturePointMemory capture_point;
};

}  // namespace soccerbiped
