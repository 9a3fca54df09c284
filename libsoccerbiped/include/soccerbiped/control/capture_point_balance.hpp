#pragma once
/// @file
/// A footstep walk on the balance-strategy seam: where and when the swing foot
/// lands is re-planned every tick from the measured divergent component of
/// motion (DCM) ξ = c + ċ/ω of a linear inverted pendulum, by step-timing
/// adaptation (step_timing.hpp); the swing ankle follows a task-space path to
/// that footstep through leg IK, stiff swing servos and gravity and velocity
/// feed-forward; what the step cannot fix, the stance ankle's centre of
/// pressure and a torso roll (the hip strategy) take up.
///
///   ω = √(g/z₀),  ξ = c + ċ/ω,  u₀ = the stance CoP's nominal point
///   (u, τ, b) = argmin of the step-timing problem;  T = ln(τ)/ω
///   CoP shift δ = (b − b_nom)/(e^{ω(T−t)} − 1), within the sole
///   torso roll = −k·(lateral DCM error left after δ), within ±limit
///
/// A swing touch (WalkCommand::swing_touch) bends the path through the point:
/// a quintic to the start of a straight run at the touch's velocity, the run,
/// then a quintic to the landing.
///
/// Walking round curves (opt-in, CapturePointDef::turn_preview): the offset
/// wanted at touch-down previews the turn of a world footstep and the next
/// one, b = R(Δψ)·(R(Δψ')·b' + d')/τ. cop_within_sole (opt-in) keeps the
/// ankle's CoP within the sole shrunk by the share of the weight the foot
/// measures (no less than cop_load_floor).
///
/// The footstep is the command's (footstep_C, relative to the stance ankle in
/// the heading frame), else one the steering gives: forward v_des·T, sideways
/// the nominal width plus v_y·T, T from the speed schedule.

#include <array>
#include <vector>

#include "soccerbiped/control/balance_strategy.hpp"
#include "soccerbiped/control/step_timing.hpp"

namespace soccerbiped {

class CapturePointBalance final : public BalanceStrategy {
 public:
  CapturePointBalance(const CapturePointDef& def, const CharacterModel& model, const LegJoints& legs, double dt);

  BalanceStrategyKind kind() const override { return BalanceStrategyKind::kCapturePoint; }
  /// No SIMBICON feedback: balance is the step's, the ankle's and the torso's.
  double feedback(const BalanceFeedbackDef&, const BalanceInputs&) const override { return 0.0; }
  /// Plans the step (footstep, time, CoP, torso roll); T [s].
  double step_duration(const BalanceInputs& in, double scheduled, double skill_scale,
                       BalanceMemory& memory) const override;
  /// The swing leg on its path, the stance ankle's CoP torque, the torso's roll.
  void place_swing(const BalanceInputs& in, BalanceMemory& memory, PoseTargets* pose) const override;
  void touchdown(const CharacterState& state, const Touchdown& t, BalanceMemory& memory) const override;
  bool waits_for_touchdown() const override { return true; }

  double omega() const { return omega_; }

 private:
  struct Request;
  struct Stance;
  Stance observe_stance(const BalanceInputs& in, CapturePointMemory& m) const;
  Request requested_step(const BalanceInputs& in, double T_nom, BalanceMemory& memory) const;
  /// A plan step's time: walked at the desired speed, at most the plan speed [s].
  double planned_step_time(double length, double v_des) const;
  double nominal_step_time(const BalanceInputs& in, const Request& req, double scheduled,
                           const CapturePointMemory& m) const;
  /// The DCM offset wanted at touch-down for the step after this one [m], S.
  Eigen::Vector2d offset_for_following(const Request& req, double stance_yaw, double inward, double tau) const;
  StepTimingProblem timing_problem(const BalanceInputs& in, const Stance& st, const Request& req, double T_nom,
                                   const CapturePointMemory& m, Eigen::Vector2d* stretch) const;
  StepTimingSolution solve_with_recovery(const BalanceInputs& in, StepTimingProblem& p, CapturePointMemory& m) const;
  Eigen::Vector2d clamp_cop(const Eigen::Vector2d& delta_S) const;
  void plan_cop_and_roll(const BalanceInputs& in, const StepTimingSolution& step, const Eigen::Vector2d& b_nom,
                         double T, CapturePointMemory& m) const;
  void track_swing_path(const BalanceInputs& in, CapturePointMemory& m) const;
  /// The least time a swing quintic over `distance` [m] needs within touch_acceleration [s].
  double quintic_time(double distance) const;
  void begin_touch(const SwingTouch& touch, double step_time, CapturePointMemory& m) const;
  void track_touch(const BalanceInputs& in, CapturePointMemory& m) const;
  void learn_impact(const Eigen::Vector2d& xi, const Eigen::Vector2d& u0, const Eigen::Matrix2d& R_S, double t,
                    CapturePointMemory& m) const;
  void swing_leg_targets(const BalanceInputs& in, const CapturePointMemory& m, PoseTargets* pose) const;
  void stance_ankle_torque(const BalanceInputs& in, const CapturePointMemory& m, PoseTargets* pose) const;
  void stance_knee_target(const BalanceInputs& in, CapturePointMemory& m, PoseTargets* pose) const;
  /// −Σ (p_b − p_j) × m_b·g over the bodies below joint j [N·m], W.
  Eigen::Vector3d gravity_torque(const CharacterState& state, int joint) const;

  CapturePointDef def_;
  LegJoints legs_;
  double dt_;
  double omega_;
  std::array<int, 2> foot_body_{-1, -1};  // by side
  std::array<int, 2> thigh_body_{-1, -1};
  std::vector<double> mass_;              // per body [kg]
  double total_mass_ = 0.0;               // [kg]
  std::vector<std::vector<int>> below_;   // per joint: the bodies it carries
  int root_ = 0;
  Eigen::Vector2d sole_min_F_ = Eigen::Vector2d::Constant(-1e9);  // the sole's contact points from the ankle, foot frame [m]
  Eigen::Vector2d sole_max_F_ = Eigen::Vector2d::Constant(1e9);
  Eigen::Vector3d toe_offset_F_ = Eigen::Vector3d::Zero();  // the toe body's centre from the ankle, foot frame [m]
};

}  // namespace soccerbiped
