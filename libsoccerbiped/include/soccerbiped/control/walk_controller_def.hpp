#pragma once
/// @file
/// The data of a SIMBICON walk controller (schema "soccerbiped.controller/1"):
/// gait states with target trajectories, PD gains, balance feedback, speed and
/// heading steering, feedback error learning. Load with
/// `load_walk_controller_file`; the runtime is `WalkController`.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/control/curve.hpp"
#include "soccerbiped/control/pd_servo.hpp"
#include "soccerbiped/control/side.hpp"
#include "soccerbiped/control/walk_command.hpp"

namespace soccerbiped {


/// Linear balance feedback on one trajectory component:
///   Δθ = cd·clamp(d·a) + cv·clamp((v − v_des)·a)
/// with d = COM − stance ankle and v the COM velocity, both in the character
/// frame, and a the sagittal (x) or coronal (y) axis of that frame.
struct BalanceFeedbackDef {
  enum class Plane { kNone, kSagittal, kCoronal };
  Plane plane = Plane::kNone;
  double cd = 0.0;  ///< [rad/m]
  double cv = 0.0;  ///< [rad·s/m]
  bool relative_to_desired_velocity = true;  ///< use v − v_des (else v)
  double d_limit = 1e3;  ///< |d·a| clamp [m]
  double v_limit = 1e3;  ///< |v·a| clamp [m/s]
};

/// One rotation of a joint target: angle(φ) about `axis`.
struct ComponentDef {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  ///< unit, in the trajectory's frame
  CatmullRomCurve angle;                            ///< base angle over phase [rad]
  bool mirror = false;  ///< negate the base angle in right stance (lateral and yaw components)
  BalanceFeedbackDef feedback;
};

/// Target orientation of one joint over a state: the product of its components.
struct TrajectoryDef {
  enum class Frame {
    kParent,     ///< R_PC_des, relative to the parent body
    kCharacter,  ///< the child's orientation in the character (heading) frame
  };
  /// Joint name, or SWING_<name> / STANCE_<name> resolved per stance to
  /// l<name> / r<name>, or "root" for the virtual torso (pelvis) target in the
  /// heading frame.
  std::string joint;
  Frame frame = Frame::kParent;
  std::vector<ComponentDef> components;
  CatmullRomCurve strength;  ///< torque multiplier over phase (empty: 1)
};

struct GaitStateDef {
  enum class Transition { kTime, kFootContact };
  enum class StanceRule { kReverse, kSame, kLeft, kRight };
  std::string name;
  double duration = 0.5;   ///< nominal T [s]; phase φ grows by dt/T
  Transition transition = Transition::kFootContact;
  double min_phase = 0.5;  ///< foot contact only counts after this phase
  int next = 0;            ///< index of the next state
  StanceRule stance = StanceRule::kReverse;  ///< stance of the next state
  std::vector<TrajectoryDef> trajectories;
};

struct JointGainsDef {
  PdGains gains;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< per child-frame axis
};

/// A point of the speed schedule: to walk at `speed`, use this step duration
/// scale and desired velocity in the feedback.
struct SpeedPoint {
  double speed = 0.0;          ///< commanded forward speed [m/s]
  double duration_scale = 1.0;  ///< multiplies every state's duration
  double v_des = 0.0;          ///< feed-forward desired velocity in the sagittal feedback [m/s]
};

struct SteeringDef {
  double default_speed = 0.9;            ///< [m/s]
  std::vector<SpeedPoint> schedule;      ///< sorted by speed; interpolated
  double speed_gain = 0.5;               ///< v_des correction per step per (m/s) of speed error
  double speed_correction_limit = 0.5;   ///< |correction| bound [m/s]
  /// Sideways: the same per-step correction, with its own gain and bound (a
  /// lower gain keeps a changing sideways command from overshooting).
  double lateral_gain = 0.5;
  double lateral_correction_limit = 0.5;
  double heading_rate = 1.0;             ///< max turn rate of the heading reference [rad/s]
  double swing_frame_lead = 0.4;         ///< swing targets lead the pelvis heading by ≤ this [rad]
};

/// Which balance strategy decides where and when the swing foot lands
/// (BalanceStrategy): "simbicon", SIMBICON's linear feedback on the swing hip.
/// "capture-point": a footstep walk (CapturePointBalance): the DCM re-planned
/// every tick with step-timing adaptation, a task-space swing foot, the stance
/// ankle's centre of pressure and a torso-roll hip strategy.
enum class BalanceStrategyKind { kSimbicon, kCapturePoint };

/// Commanded footsteps under the simbicon strategy (WalkCommand::footstep_C). The balance-feedback swing is
/// kept: a swing put on the request by leg IK lost balance within three steps.
/// Length is bought with step time, T = (L − d₀ − lead)/v, from the COM's place
/// d₀ and speed v at the step's start and where the foot lands ahead of the COM
/// (learned per side from every step), less the model's error (low-passed over
/// every step). The width is a per-step integrator on the swing-hip roll.
struct FootstepDef {
  double time_scale_min = 0.6;     ///< bounds on a step's time scale
  double time_scale_max = 1.6;
  double length_rate = 0.5;        ///< low-pass rate, per step, of the timing model's length error
  double length_bias_limit = 0.2;  ///< [m]
  /// Per step, of the width error, as a swing-hip roll (both sides alike: a
  /// bias on one side only moves the COM sideways and the next step errs more).
  double width_gain = 0.3;
  double width_bias_limit = 0.15;  ///< [m]
};

/// The capture-point strategy's data (WalkControllerDef::capture_point). Frames:
/// S is the stance foot's (its yaw about z); lengths forward, widths outward.
struct CapturePointDef {
  double com_height = 0.95;            ///< z₀ of the pendulum [m]: ω = √(g/z₀)
  double gravity = 9.8;                ///< [m/s²]
  // Footsteps and their timing.
  /// The nominal step time is the gait state's duration times the speed
  /// schedule's scale, held within these bounds [s].
  double step_time_min = 0.45;         ///< [s]
  double step_time_max = 0.8;          ///< [s]
  double step_width = 0.2;             ///< nominal distance between the ankles, sideways [m]
  Eigen::Vector2d length_range{-0.35, 0.75};  ///< step forward of the stance ankle, S [m]
  Eigen::Vector2d width_range{0.08, 0.45};    ///< step toward the swing side, S [m]
  /// Weights of the step-timing problem (StepTimingProblem): footstep, time, DCM offset.
  /// A requested footstep is held hard; free walking lets the step move.
  double weight_footstep = 100.0, weight_time = 1.0, weight_offset = 1.0;
  double weight_footstep_lateral = 100.0;  ///< across the step (the width)
  double free_weight_footstep = 1.0;
  /// The footstep weights fall as 1/(1 + (e/yield_error)²) with the DCM error e
  /// the nominal step would leave at touch-down [m].
  double yield_error = 0.05;
  double max_length_change = 0.15;     ///< a free walk's step grows or shrinks by at most this per step [m]
  /// A requested step is timed to be walked at the desired speed, at most this [m/s].
  double plan_speed = 0.7;
  double plan_deceleration = 0.1;      ///< per step, from the speed the walker has toward plan_speed [m/s]
  // The stance ankle's centre of pressure, S, about the ankle [m].
  double cop_nominal_x = 0.05;
  Eigen::Vector2d cop_x_range{-0.05, 0.13};
  double cop_y_limit = 0.04;
  /// The learned CoP bias (CapturePointMemory::cop_bias_S): rate per step [0, 1] and bound [m].
  double model_rate = 0.3, model_limit = 0.15;
  /// The touch-down's DCM loss (CapturePointMemory::impact_gain, impact_lateral):
  /// its starting values, the step length L₀ below which it is nil [m], how long
  /// after touch-down it is measured [s], and the learning rate per step.
  double impact_gain = 0.2, impact_length = 0.27, impact_lateral = 0.009;
  double impact_window = 0.04, impact_rate = 0.2;
  bool impact_in_free_walk = true;     ///< plan free steps with the loss too (else only requested ones)
  /// A step whose model error is larger than this was disturbed (a push, a slip): not learned from [m].
  double model_outlier = 0.04;
  // The hip strategy: torso roll per metre of lateral DCM error left at touch-down [rad/m], and its limit [rad].
  double torso_roll_gain = 40.0, torso_roll_limit = 0.5;
  double torso_roll_rate = 4.0;        ///< [rad/s]
  double contact_force = 20.0;         ///< the stance foot carries the weight above this force [N]
  /// The stance knee's target straightens from the knee's angle at the step's
  /// start to the pose's at most this fast [rad/s]; 0: the pose's at once.
  /// A step that stops the walker lands on a knee bent ~1 rad: the pose's
  /// 0.3 rad at once kicked the pelvis 10 cm up, the swing foot could not
  /// reach the ground, and the step ran long and fell (ODE). Opt-in: at 10,
  /// with the sole's grip, the footstep dribble scores more on ODE and Bullet,
  /// but on MuJoCo its soft-touch start falls (10, 15) or touches the ball
  /// harder than 2.2 m/s (20) (libsoccerbiped/docs/experiments.md).
  double stance_knee_rate = 0.0;
  // The swing foot.
  double clearance = 0.08;             ///< apex above the ground [m]
  double clearance_shape = 0.7;        ///< height = clearance·sin(π·s^shape), s = t/T
  double reach_fraction = 0.8;         ///< the foot is over its target at this share of T
  double touchdown_depth = 0.03;       ///< past T it aims this far below the ground [m]
  double ankle_height = 0.053;         ///< ankle above the ground with the sole flat [m]
  GainScale swing_hip_gain_scale{10.0, 6.0}, swing_knee_gain_scale{2.2, 1.0};
  /// A swing touch (WalkCommand::swing_touch): the toe runs at the touch's
  /// velocity from `touch_run` before the touch to `touch_follow` after it [s];
  /// the landing then has at least `touch_landing` [s] (the step is lengthened
  /// for it). When the command gives no time, the touch comes at
  /// `touch_share` of the step, or later if the foot's way to the run would
  /// need more than `touch_acceleration` [m/s²]; the landing after it is
  /// timed by the same bound. Walking steps peak near 30; in the footstep
  /// dribble 22 cut the touch step from 0.63 to 0.58 s with no more falls,
  /// 30 fell in 12 of 40 (the foot strays from its path onto the ball).
  double touch_run = 0.05, touch_follow = 0.03, touch_landing = 0.15, touch_share = 0.55;
  double touch_acceleration = 22.0;
  double touch_descent = 0.05;  ///< after a touch's landing path, the step lasts at least this [s]
  bool velocity_feedforward = true;    ///< the servos damp toward the path's joint velocities
  bool gravity_feedforward = true;     ///< the swing servos carry the leg's weight
  /// Walking round a curve: the DCM offset wanted at touch-down previews the
  /// turn of a footstep asked in the world and of the one after it, so the
  /// DCM runs inside the turn (off: the straight walk's offset, turned with
  /// the stance foot). With cop_within_sole, 20-step plans turning 0.3 rad a
  /// step land within 2 cm; off, 0.2 rad a step falls.
  bool turn_preview = false;
  /// The stance ankle's CoP torque, made for the whole weight, keeps its CoP
  /// within the sole (less a margin) shrunk by the share of the weight the
  /// foot measures now: on a foot that carries less (a turning step's vault,
  /// a short step out of a walk) a whole-weight torque for a CoP near the
  /// edge puts the real one past it and rolls the foot over.
  bool cop_within_sole = false;
  /// With cop_within_sole, the least share of the weight the sole is shrunk
  /// to [1], in [0, 1], while the load moves between the feet: a limit that
  /// shrank with the load to nothing would give up the DCM's control then.
  double cop_load_floor = 0.0;
};

struct FelDef {
  bool enabled = false;
  int bins = 100;        ///< phase bins per state (20..1000)
  double rate = 0.1;     ///< α in τ_ff ← (1−α)·τ_ff + α·(τ_ff + τ_fb)
  /// Also learn on the swing leg (while its foot is in the air). Off by
  /// default: measured on both engines it destabilises the walk within 6–35 s.
  bool learn_swing_leg = false;
  /// A joint learns only if its horizontal kp is at least this multiple of the
  /// gravity stiffness m·g·h of the bodies it holds up (h: their COM height
  /// above the joint in the zero pose). Phase-indexed learning cannot steady
  /// an inverted load that the servo barely holds: on this character the
  /// spine diverged at ratios 1.05–1.47, held at 1.68, and at 2.1 held on both
  /// engines but tracked worse on Bullet (0.31 rad against 0.26). 0 disables.
  double min_gravity_ratio = 2.5;
  /// Learn only while the pelvis heading is within this of the commanded one
  /// [rad]. A turn's feedback is the turn's, not the phase's: learned into the
  /// tables it came back as a yaw torque against the next turn, and the
  /// dribble (which turns all the time) circled instead of scoring.
  double max_heading_error = 0.2;
  /// Learn the virtual torso's torque (the pelvis held through the hips). The
  /// footstep walk keeps it off: there the torso's feedback is balance at work
  /// (the torso-roll hip strategy, a heading turned at every planned step), and
  /// played back at the next step's phase it spun the stance sole and cost the
  /// low-gain dribble most of its starts (experiments.md, 2026-12-25).
  bool learn_torso = true;
  /// Ball-aware learning (FEL that knows the ball's proximity,
  /// mass and contact force). Steps whose swing plays the ball
  /// (WalkCommand::ball_step: a tap or a kick, chosen because the ball is near)
  /// learn in tables of their own. For impact_window after a foot–ball contact
  /// begins, the feedback is learned per unit of the contact's impulse
  /// (∫ contact force dt = ball mass × its change of velocity) over the time
  /// since it began, and played back scaled by the impulse of the contact at
  /// hand: a heavier ball or a harder tap gets a proportionally larger torque.
  bool ball_aware = false;
  double impact_window = 0.3;  ///< [s]
};

struct WalkControllerDef {
  std::string name;
  std::string source;                    ///< the file it came from (for messages)
  PdMode pd_mode = PdMode::kExplicit;
  std::vector<JointGainsDef> joint_gains;  ///< model joint order
  JointGainsDef root_gains{{3000.0, 300.0}, {1.0, 1.0, 0.2}};
  std::vector<GaitStateDef> states;
  int start_state = 0;
  Side start_stance = Side::kLeft;
  double contact_force = 20.0;           ///< swing foot + toes vertical force that counts as a touch-down [N]
  /// The hips' yaw torque on a leg whose sole carries a load f_z is held
  /// within ±sole_twist_radius·f_z [m] (0: unbounded): the twist the sole can
  /// take before it spins. The ankle has no yaw axis, so a hip's yaw torque
  /// (the pelvis's heading servo, through the stance hip) reaches the sole
  /// whole; past the sole's grip it turned the stance foot 0.4-0.8 rad in a step.
  double sole_twist_radius = 0.0;
  SteeringDef steering;
  BalanceStrategyKind balance = BalanceStrategyKind::kSimbicon;
  FootstepDef footstep;
  CapturePointDef capture_point;
  FelDef fel;
};

}  // namespace soccerbiped
