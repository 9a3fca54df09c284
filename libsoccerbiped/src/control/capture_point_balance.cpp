#include "soccerbiped/control/capture_point_balance.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/control/pd_servo.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/model/leg_ik.hpp"

namespace soccerbiped {
namespace {

constexpr double kVelocityProbe = 0.01;  // the IK's joint velocities by a finite step along the path [s]
constexpr double kSoleMargin = 0.01;     // the stance CoP kept this far inside the sole's edge [m]

Eigen::Matrix2d rotation2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

Eigen::Vector3d on_ground(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

}  // namespace

struct CapturePointBalance::Request {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // the swing ankle's target [m]
  double yaw = 0.0;                               // the landing foot's [rad]
  bool requested = false;                         // the command's (held hard), not the free walk's
  double following_length = 0.0;                  // the step after it, for the DCM offset wanted [m]
  double following_width = 0.0;                   // and its width [m]
  std::optional<double> following_turn;           // and its turn [rad]; empty: not known (straight)
  bool turns = false;                             // a footstep with its own yaw: the DCM offset previews the turn
};

CapturePointBalance::CapturePointBalance(const CapturePointDef& def, const CharacterModel& model,
                                         const LegJoints& legs, double dt)
    : def_(def), legs_(legs), dt_(dt), omega_(std::sqrt(def.gravity / def.com_height)), root_(model.root) {
  for (int side = 0; side < 2; ++side) {
    foot_body_[side] = model.joints[legs.ankle[side]].child;
    thigh_body_[side] = model.joints[legs.knee[side]].parent;
  }
  // The toe body's centre from the ankle, in the foot's frame (the zero pose's).
  const JointDef& ankle = model.joints[legs.ankle[0]];
  for (const JointDef& j : model.joints)
    if (j.parent == ankle.child) toe_offset_F_ = j.anchor_P - j.anchor_C - ankle.anchor_C;
  // The sole's extent from the ankle, in the foot's frame: where its contact points are.
  const std::vector<Eigen::Vector3d>& sole = model.bodies[ankle.child].contact_points_B;
  if (!sole.empty()) {
    sole_min_F_ = sole_max_F_ = (sole.front() - ankle.anchor_C).head<2>();
    for (const Eigen::Vector3d& p_F : sole) {
      sole_min_F_ = sole_min_F_.cwiseMin((p_F - ankle.anchor_C).head<2>());
      sole_max_F_ = sole_max_F_.cwiseMax((p_F - ankle.anchor_C).head<2>());
    }
  }
  mass_.resize(model.bodies.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) mass_[b] = model.bodies[b].mass;
  total_mass_ = model.total_mass();
  // Joints come parent-first: a body is below joint j if its chain reaches j's child.
  below_.resize(model.joints.size());
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    std::vector<bool> in(model.bodies.size(), false);
    in[model.joints[j].child] = true;
    for (std::size_t k = j + 1; k < model.joints.size(); ++k)
      if (in[model.joints[k].parent]) in[model.joints[k].child] = true;
    for (std::size_t b = 0; b < in.size(); ++b)
      if (in[b]) below_[j].push_back(static_cast<int>(b));
  }
}

CapturePointBalance::Request CapturePointBalance::requested_step(const BalanceInputs& in, double T_nom,
                                                                 BalanceMemory& memory) const {
  CapturePointMemory& m = memory.capture_point;
  const bool fresh = in.step_start || !m.started;
  const std::optional<Eigen::Vector2d>& f = in.command.footstep_C;
  if (const std::optional<FootstepTarget>& w = in.command.footstep_W) {
    // A request in the world, as it stands this tick.
    m.request_W = w->p_W;
    m.request_yaw = w->yaw;
    m.request_C = rotation2(w->yaw).transpose() * (w->p_W - in.p_WStanceAnkle.head<2>());
    m.requested = true;
    m.free_step_length = m.request_C.x();  // a free walk after the plan grows from here
    m.following_length = m.request_C.x();
    m.following_width = std::abs(m.request_C.y());
    if (const std::optional<FootstepTarget>& next = in.command.next_footstep_W) {
      // The sideways DCM offset at touch-down is wanted for the step after.
      // Along the step the learned touch-down loss assumes the next step is
      // like this one (previewing its length and time fell more often).
      const Eigen::Vector2d following_C = rotation2(w->yaw).transpose() * (next->p_W - w->p_W);
      m.following_width = std::abs(following_C.y());
      m.following_turn = wrap_angle(next->yaw - w->yaw);
    } else {
      m.following_turn.reset();
    }
  } else if (f && (fresh || !m.requested || *f != m.request_C)) {
    // A request relative to the stance ankle is fixed in the world when the
    // step begins, in the frame of the heading the walk steers to (the
    // pelvis's own yaw rocks), and again when it changes.
    if (fresh || !m.requested) m.request_yaw = in.heading_reference;
    m.request_W = in.p_WStanceAnkle.head<2>() + rotation2(m.request_yaw) * *f;
    m.request_C = *f;
    m.requested = true;
    m.following_length = f->x();
    m.following_width = std::abs(f->y());
    m.following_turn.reset();
    m.free_step_length = f->x();
  } else if (!f) {
    // Free walking: the step the steering's desired speed asks for, grown or shrunk gently.
    m.request_yaw = in.heading_reference;
    const double wanted = in.v_des * T_nom;
    if (fresh || m.requested)
      m.free_step_length = std::clamp(wanted, m.free_step_length - def_.max_length_change,
                                      m.free_step_length + def_.max_length_change);
    const double outward = in.stance == Side::kLeft ? -1.0 : 1.0;  // toward the swing side
    const Eigen::Vector2d step(m.free_step_length, outward * def_.step_width + in.v_lateral_ref * T_nom);
    m.request_W = in.p_WStanceAnkle.head<2>() + rotation2(m.request_yaw) * step;
    m.requested = false;
    m.following_length = m.free_step_length;
    m.following_width = def_.step_width;
    m.following_turn.reset();
  }
  return Request{m.request_W, m.request_yaw, m.requested, m.following_length, m.following_width, m.following_turn,
                 in.command.footstep_W.has_value()};
}

// The stance this tick: its frame S, nominal CoP point u₀, the DCM, and the
// pivot the pendulum turns about (u₀ plus the CoP bias learned for this side).
struct CapturePointBalance::Stance {
  int side = 0;
  double yaw = 0.0;                                // [rad]
  Eigen::Matrix2d R_S = Eigen::Matrix2d::Identity();
  Eigen::Vector2d u0 = Eigen::Vector2d::Zero();    // [m], W
  Eigen::Vector2d xi = Eigen::Vector2d::Zero();    // [m], W
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();  // [m], S
  Eigen::Vector2d pivot = Eigen::Vector2d::Zero(); // [m], W
};

double CapturePointBalance::step_duration(const BalanceInputs& in, double scheduled, double skill_scale,
                                          BalanceMemory& memory) const {
  CapturePointMemory& m = memory.capture_point;
  const Stance stance = observe_stance(in, m);
  const double T_guess = std::clamp(scheduled * skill_scale, def_.step_time_min, def_.step_time_max);
  const Request req = requested_step(in, T_guess, memory);
  m.started = true;
  const double T_nom = nominal_step_time(in, req, T_guess, m);
  Eigen::Vector2d stretch;
  StepTimingProblem p = timing_problem(in, stance, req, T_nom, m, &stretch);
  const StepTimingSolution step = solve_with_recovery(in, p, m);

  const double T = std::log(step.tau) / omega_;
  const Eigen::Vector2d u = step.u.cwiseQuotient(stretch);
  const Eigen::Vector2d cop_S(def_.cop_nominal_x, 0.0);
  m.landing_yaw = req.yaw;
  m.landing_W = on_ground(stance.pivot + stance.R_S * u - rotation2(req.yaw) * cop_S, def_.ankle_height);
  m.step_duration = T;
  memory.footstep_target_W.reset();
  if (req.requested) memory.footstep_target_W = on_ground(req.p_W, in.p_WStanceAnkle.z());
  plan_cop_and_roll(in, step, p.b_nom, T, m);
  m.offset_S = p.a * step.tau - u;  // before the touch-down's loss (what learn_impact compares with)
  // For the model's learning: the CoP commanded, weighted as the DCM feels it.
  m.cop_integral_S += omega_ * std::exp(-omega_ * in.step_time) * m.cop_offset_S * dt_;
  return T;
}

CapturePointBalance::Stance CapturePointBalance::observe_stance(const BalanceInputs& in, CapturePointMemory& m) const {
  const CharacterState& s = in.state;
  Stance st;
  st.side = index_of(in.stance);
  st.yaw = heading_of(s.bodies[foot_body_[st.side]].q_WB);
  st.R_S = rotation2(st.yaw);
  st.u0 = in.p_WStanceAnkle.head<2>() + st.R_S * Eigen::Vector2d(def_.cop_nominal_x, 0.0);
  st.xi = s.p_WCom.head<2>() + s.v_WCom.head<2>() / omega_;
  m.dcm_W = st.xi;
  if (!m.started) {
    m.impact_gain = def_.impact_gain;
    m.impact_lateral = def_.impact_lateral;
  }
  if (m.impact_pending && in.step_time >= def_.impact_window) learn_impact(st.xi, st.u0, st.R_S, in.step_time, m);
  if (in.step_start) {
    m.u0_W = st.u0;
    m.stance_yaw = st.yaw;
    m.step_start_dcm_S = st.R_S.transpose() * (st.xi - st.u0);
    m.cop_integral_S.setZero();
    m.step_start_speed = (st.R_S.transpose() * s.v_WCom.head<2>()).x();
  }
  st.bias = m.cop_bias_S[st.side];
  st.pivot = st.u0 + st.R_S * st.bias;
  return st;
}

double CapturePointBalance::planned_step_time(double length, double v_des) const {
  return std::abs(length) / std::max(0.1, std::min(v_des, def_.plan_speed));
}

double CapturePointBalance::nominal_step_time(const BalanceInputs& in, const Request& req, double scheduled,
                                              const CapturePointMemory& m) const {
  // The speed schedule's, as a skill scales it; a requested step is timed to
  // be walked at the desired speed (at most the plan speed), or as it asks.
  double T = scheduled;
  if (req.requested) T = planned_step_time(m.request_C.x(), in.v_des);
  if (in.command.footstep_W && in.command.footstep_W->duration) T = *in.command.footstep_W->duration;
  return std::clamp(T, def_.step_time_min, def_.step_time_max);
}

Eigen::Vector2d CapturePointBalance::offset_for_following(const Request& req, double stance_yaw, double inward,
                                                          double tau) const {
  // One step of preview: the offset b' the step after should end with (the
  // straight walk's, turned as that step turns), taken back through it,
  // b = R(Δψ)·(R(Δψ')·b' + d')/τ, d' that step in the new foot's frame. On a
  // turn this moves the DCM toward the turn's inside, as a walk round a curve
  // needs; walking straight it is (L/(τ − 1), ±W/(1 + τ)). Only a footstep
  // asked in the world turns: in the free walk the stance foot's yaw against
  // the heading is wobble, not a turn, and following it fell more often.
  // Off (CapturePointDef::turn_preview), the straight walk's offset.
  if (!def_.turn_preview || !req.turns)
    return {req.following_length / (tau - 1.0), inward * req.following_width / (1.0 + tau)};
  const double turn = wrap_angle(req.yaw - stance_yaw);
  const double turn_next = req.following_turn.value_or(0.0);  // not known: straight
  const Eigen::Vector2d d_next(req.following_length, inward * req.following_width);
  const Eigen::Vector2d b_next(d_next.x() / (tau - 1.0), -d_next.y() / (1.0 + tau));
  return rotation2(turn) * (rotation2(turn_next) * b_next + d_next) / tau;
}

StepTimingProblem CapturePointBalance::timing_problem(const BalanceInputs& in, const Stance& st, const Request& req,
                                                      double T_nom, const CapturePointMemory& m,
                                                      Eigen::Vector2d* stretch) const {
  // In S, relative to the pivot (CoP points, not ankles).
  const Eigen::Vector2d cop_S(def_.cop_nominal_x, 0.0);
  StepTimingProblem p;
  p.a = st.R_S.transpose() * (st.xi - st.pivot) * std::exp(-omega_ * in.step_time);
  p.u_nom = st.R_S.transpose() * (req.p_W + rotation2(req.yaw) * cop_S - st.pivot);
  p.tau_nom = std::exp(omega_ * T_nom);
  const double inward = in.stance == Side::kLeft ? 1.0 : -1.0;  // from the new foot back toward this one
  // The offset wanted after the touch-down, and so before it: plus what the
  // touch-down takes, k·(L − L₀) along the step (longer steps lose more: the
  // problem is solved for u' = (1 + k, 1)·u) and a constant sideways.
  const Eigen::Vector2d b_after = offset_for_following(req, st.yaw, inward, p.tau_nom);
  const double excess_nom = p.u_nom.x() + st.bias.x() - def_.impact_length;  // the step's length past L₀
  const bool impact_modelled = req.requested || def_.impact_in_free_walk;
  const double k = impact_modelled && excess_nom > 0.0 ? m.impact_gain : 0.0;
  *stretch = Eigen::Vector2d(1.0 + k, 1.0);
  const Eigen::Vector2d impact_offset(k * (st.bias.x() - def_.impact_length),
                                      impact_modelled ? -inward * m.impact_lateral : 0.0);
  p.b_nom = b_after + impact_offset;
  p.u_nom = stretch->cwiseProduct(p.u_nom);
  const double outward = -inward;
  const double y0 = outward * def_.width_range.x(), y1 = outward * def_.width_range.y();
  p.u_min = stretch->cwiseProduct(Eigen::Vector2d(def_.length_range.x(), std::min(y0, y1)) - st.bias);
  p.u_max = stretch->cwiseProduct(Eigen::Vector2d(def_.length_range.y(), std::max(y0, y1)) - st.bias);
  p.tau_min = std::max(std::exp(omega_ * def_.step_time_min), std::exp(omega_ * (in.step_time + dt_)));
  if (m.touch_active) {
    p.tau_min = std::max(p.tau_min, std::exp(omega_ * (m.touch_landing_time + def_.touch_descent)));
  }
  p.tau_max = std::max(std::exp(omega_ * def_.step_time_max), p.tau_min);
  p.w_u = (req.requested ? Eigen::Vector2d(def_.weight_footstep, def_.weight_footstep_lateral)
                         : Eigen::Vector2d::Constant(def_.free_weight_footstep))
              .cwiseQuotient(stretch->cwiseAbs2());
  p.w_tau = def_.weight_time;
  p.w_b = def_.weight_offset;
  return p;
}

StepTimingSolution CapturePointBalance::solve_with_recovery(const BalanceInputs& in, StepTimingProblem& p,
                                                            CapturePointMemory& m) const {
  // With the footstep held as asked, what the CoP can take of the DCM error
  // at touch-down; past that (a push), the footstep yields, as much as the
  // rest needs, and the problem is solved again for the CoP's share.
  const StepTimingSolution held = solve_step_timing(p);
  const double gain = std::exp(omega_ * std::max(std::log(held.tau) / omega_ - in.step_time, 0.0)) - 1.0;
  const Eigen::Vector2d error = held.b - p.b_nom;
  const Eigen::Vector2d cop = clamp_cop(error / std::max(gain, 1e-3));
  const Eigen::Vector2d residual = error - gain * cop;
  m.nominal_error_S = residual;
  const double yield = 1.0 + (residual / def_.yield_error).squaredNorm();
  if (yield < 1.0 + 1e-3) return held;
  StepTimingProblem recovery = p;
  recovery.w_u = p.w_u / yield;
  recovery.b_nom = p.b_nom + gain * cop;
  const StepTimingSolution moved = solve_step_timing(recovery);
  return moved;
}

Eigen::Vector2d CapturePointBalance::clamp_cop(const Eigen::Vector2d& delta) const {
  return {std::clamp(delta.x(), def_.cop_x_range.x() - def_.cop_nominal_x, def_.cop_x_range.y() - def_.cop_nominal_x),
          std::clamp(delta.y(), -def_.cop_y_limit, def_.cop_y_limit)};
}

void CapturePointBalance::plan_cop_and_roll(const BalanceInputs& in, const StepTimingSolution& step,
                                            const Eigen::Vector2d& b_nom, double T, CapturePointMemory& m) const {
  // What the step leaves of the DCM error at touch-down, the CoP held off its
  // nominal point for the time left takes up: ξ(T) moves by −δ·(e^{ωΔ} − 1).
  const double gain = std::exp(omega_ * std::max(T - in.step_time, 0.0)) - 1.0;
  const Eigen::Vector2d error = step.b - b_nom;
  const Eigen::Vector2d delta = clamp_cop(error / std::max(gain, 1e-3));
  m.cop_offset_S = delta;
  m.offset_S = step.b;
  m.offset_nominal_S = b_nom;
  // Sideways what the sole cannot, the torso's roll (the hip strategy).
  const double residual_y = error.y() - delta.y() * gain;
  const double roll = std::clamp(-def_.torso_roll_gain * residual_y, -def_.torso_roll_limit, def_.torso_roll_limit);
  const double max_change = def_.torso_roll_rate * dt_;
  m.torso_roll += std::clamp(roll - m.torso_roll, -max_change, max_change);
}

void CapturePointBalance::place_swing(const BalanceInputs& in, BalanceMemory& memory, PoseTargets* pose) const {
  CapturePointMemory& m = memory.capture_point;
  track_swing_path(in, m);
  swing_leg_targets(in, m, pose);
  stance_ankle_torque(in, m, pose);
  stance_knee_target(in, m, pose);
  pose->q_root_C = Eigen::Quaterniond(Eigen::AngleAxisd(m.torso_roll, Eigen::Vector3d::UnitX())) * pose->q_root_C;
}

void CapturePointBalance::track_swing_path(const BalanceInputs& in, CapturePointMemory& m) const {
  const CharacterState& s = in.state;
  const int sw = index_of(in.swing);
  if (in.step_start) {
    m.swing.p = s.joints[legs_.ankle[sw]].anchor_W;
    m.swing.v = s.bodies[foot_body_[sw]].v_WB;
    m.swing.a.setZero();
    m.touch_active = false;
  }
  if (in.command.swing_touch && !m.touch_active) begin_touch(*in.command.swing_touch, in.step_time, m);
  if (m.touch_active && in.step_time + dt_ <= m.touch_time + def_.touch_follow) {
    track_touch(in, m);
    return;
  }
  const double T = m.step_duration;
  // Over the target at a share of T (a touch's landing: when it can be, if later).
  const double reach = std::max(def_.reach_fraction * T, m.touch_active ? m.touch_landing_time : 0.0) - in.step_time;
  PathState next = min_jerk_step(m.swing, m.landing_W, Eigen::Vector3d::Zero(), reach, dt_);
  const double progress = (in.step_time + dt_) / T;
  if (m.touch_active && progress < 1.0) {
    // After a touch: straight to the landing (the quintic's own height), then down.
    m.swing = next;
    return;
  }
  // Height: up and over on the step's clock, then a little below the ground so it lands.
  if (progress < 1.0) {
    next.p.z() = def_.ankle_height + swing_height(progress, def_.clearance, def_.clearance_shape);
    next.v.z() = swing_height_rate(progress, def_.clearance, def_.clearance_shape) / T;
  } else {
    next.p.z() = def_.ankle_height - def_.touchdown_depth;
    next.v.z() = 0.0;
  }
  next.a.z() = 0.0;
  m.swing = next;
}

double CapturePointBalance::quintic_time(double distance) const {
  // A quintic's peak acceleration over a distance d in time t is about 5.77·d/t².
  return std::sqrt(5.77 * distance / def_.touch_acceleration);
}

void CapturePointBalance::begin_touch(const SwingTouch& touch, double step_time, CapturePointMemory& m) const {
  m.touch_active = true;
  m.touch_v_W = touch.v_W;
  // The toe is rigid on the flat foot, turned as it will land.
  const Eigen::Vector2d toe_xy = rotation2(m.landing_yaw) * toe_offset_F_.head<2>();
  m.touch_ankle_W = touch.p_W - Eigen::Vector3d(toe_xy.x(), toe_xy.y(), toe_offset_F_.z());
  m.touch_wind_up_W = touch.wind_up_W;
  m.touch_wind_up_time = touch.wind_up_W ? touch.wind_up_time : 0.0;
  const Eigen::Vector3d p_run = m.touch_ankle_W - m.touch_v_W * def_.touch_run;
  if (touch.time) {
    m.touch_time = *touch.time;
  } else if (touch.wind_up_W) {
    // From rest at the wind-up, a quintic ending at speed V over distance d
    // swings back first when it takes longer than 2.5·d/V: it takes that.
    const double d = (p_run - *touch.wind_up_W).norm();
    const double V = std::max(m.touch_v_W.norm(), 1e-3);
    m.touch_time = std::max(step_time, touch.wind_up_time) + 2.5 * d / V + def_.touch_run;
  } else {
    const double approach = quintic_time((p_run - m.swing.p).norm());
    m.touch_time = std::max(def_.touch_share * m.step_duration, step_time + approach + def_.touch_run);
  }
  // The landing gets its time, as gentle as the approach (to the landing as
  // planned now; fixed for the step, or a longer step would ask for more).
  const Eigen::Vector3d p_follow = m.touch_ankle_W + m.touch_v_W * def_.touch_follow;
  const double landing = std::max(def_.touch_landing, quintic_time((m.landing_W - p_follow).norm()));
  m.touch_landing_time = m.touch_time + def_.touch_follow + landing;
}

void CapturePointBalance::track_touch(const BalanceInputs& in, CapturePointMemory& m) const {
  const double t_next = in.step_time + dt_;
  const double run_start = m.touch_time - def_.touch_run;
  if (m.touch_wind_up_W && t_next < m.touch_wind_up_time) {
    m.swing = min_jerk_step(m.swing, *m.touch_wind_up_W, Eigen::Vector3d::Zero(), m.touch_wind_up_time - in.step_time, dt_);
  } else if (t_next < run_start) {
    // To the start of the run, arriving at the touch's velocity.
    const Eigen::Vector3d p_run = m.touch_ankle_W - m.touch_v_W * def_.touch_run;
    m.swing = min_jerk_step(m.swing, p_run, m.touch_v_W, run_start - in.step_time, dt_);
  } else {
    // Through the point at constant velocity.
    m.swing = PathState{m.touch_ankle_W + m.touch_v_W * (t_next - m.touch_time), m.touch_v_W, Eigen::Vector3d::Zero()};
  }
}

void CapturePointBalance::swing_leg_targets(const BalanceInputs& in, const CapturePointMemory& m,
                                            PoseTargets* pose) const {
  const CharacterState& s = in.state;
  const int sw = index_of(in.swing);
  const int hip = legs_.hip[sw], knee = legs_.knee[sw], ankle = legs_.ankle[sw];
  const Eigen::Vector3d& p_WHip = s.joints[hip].anchor_W;
  const Eigen::Quaterniond q_WF = in.q_WCsw;  // the IK's frame: +y is the knee axis
  const Eigen::Vector3d p_HA_F = q_WF.conjugate() * (m.swing.p - p_WHip);
  const LegIkSolution ik = solve_leg_ik(legs_.geometry[sw], p_HA_F);
  pose->q[hip] = ik.q_FT;
  pose->character_frame[hip] = true;
  pose->q[knee] = Eigen::Quaterniond(Eigen::AngleAxisd(ik.knee, Eigen::Vector3d::UnitY()));
  pose->character_frame[knee] = false;
  pose->q[ankle] = heading_rotation(m.landing_yaw - heading_of(q_WF));  // sole flat, turned to land
  pose->character_frame[ankle] = true;
  pose->gain_scale[hip] = def_.swing_hip_gain_scale;
  pose->gain_scale[knee] = def_.swing_knee_gain_scale;
  if (def_.velocity_feedforward) {
    // The joint velocities that move the ankle along the path (the hip moves with the pelvis).
    const BodyState& pelvis = s.bodies[root_];
    const Eigen::Vector3d v_WHip = pelvis.v_WB + pelvis.w_WB.cross(p_WHip - pelvis.p_WB);
    const Eigen::Vector3d dp_F = q_WF.conjugate() * (m.swing.v - v_WHip) * kVelocityProbe;
    const LegIkSolution ahead = solve_leg_ik(legs_.geometry[sw], p_HA_F + dp_F);
    pose->w_des_W[hip] = q_WF * (rotation_error(ik.q_FT, ahead.q_FT) / kVelocityProbe);
    const double knee_rate = (ahead.knee - ik.knee) / kVelocityProbe;
    pose->w_des_W[knee] = s.bodies[thigh_body_[sw]].q_WB * (knee_rate * Eigen::Vector3d::UnitY());
  }
  if (def_.gravity_feedforward)
    for (int j : {hip, knee, ankle}) pose->tau_ff_W[j] += gravity_torque(s, j);
}

void CapturePointBalance::stance_ankle_torque(const BalanceInputs& in, const CapturePointMemory& m,
                                              PoseTargets* pose) const {
  const CharacterState& s = in.state;
  const int st = index_of(in.stance);
  const int ankle = legs_.ankle[st];
  const double yaw_st = heading_of(s.bodies[foot_body_[st]].q_WB);
  // The sole flat where it is; the centre of pressure set by the ankle's torque.
  pose->q[ankle] = heading_rotation(yaw_st - heading_of(in.q_WC));
  pose->character_frame[ankle] = true;
  // The weight it carries, not the measured force: that one spikes at every
  // contact event, and a torque that followed it would rock the foot off.
  // Optionally no more than the sole can take under the load it has now: a
  // torque for the whole weight on a foot that carries less (the vault of a
  // turning step) puts the CoP past the sole's edge and rolls the foot over.
  const double f_measured = s.foot_grf_W[st].z();
  if (!(f_measured > def_.contact_force)) return;
  const double f_z = total_mass_ * def_.gravity;
  Eigen::Vector2d r_F = Eigen::Vector2d(def_.cop_nominal_x, 0.0) + m.cop_offset_S;
  if (def_.cop_within_sole) {
    // The CoP the torque makes under the load now, r·f_z / f, within the sole less a margin.
    // While the load moves between the feet the share keeps a floor: a sole that
    // shrank with the load to nothing would give up the DCM's control then.
    const double share = std::max(def_.cop_load_floor, std::min(f_measured, f_z) / f_z);
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(kSoleMargin);
    r_F = r_F.cwiseMax((sole_min_F_ + margin) * share).cwiseMin((sole_max_F_ - margin) * share);
  }
  const Eigen::Vector2d r_W = rotation2(yaw_st) * r_F;
  // On the foot: −r × F for a vertical ground force F at r from the ankle.
  pose->tau_ff_W[ankle] += Eigen::Vector3d(-r_W.y() * f_z, r_W.x() * f_z, 0.0);
}

void CapturePointBalance::stance_knee_target(const BalanceInputs& in, CapturePointMemory& m,
                                             PoseTargets* pose) const {
  if (!(def_.stance_knee_rate > 0.0)) return;
  const int knee = legs_.knee[index_of(in.stance)];
  const double angle_now = y_hinge_angle(in.state.joints[knee].q_PC);  // flexion positive
  if (in.step_start || !m.stance_knee_start) m.stance_knee_start = angle_now;
  // Bending is never held back; straightening from a deep landing is, so the
  // pelvis does not rise faster than the swing leg can follow it down.
  const double angle_pose = y_hinge_angle(pose->q[knee]);
  const double angle = std::max(angle_pose, *m.stance_knee_start - def_.stance_knee_rate * in.step_time);
  pose->q[knee] = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()));
}

Eigen::Vector3d CapturePointBalance::gravity_torque(const CharacterState& state, int joint) const {
  const Eigen::Vector3d g_W(0.0, 0.0, -def_.gravity);
  const Eigen::Vector3d& p_WJ = state.joints[joint].anchor_W;
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  for (int b : below_[joint]) tau -= (state.bodies[b].p_WB - p_WJ).cross(mass_[b] * g_W);
  return tau;
}

void CapturePointBalance::learn_impact(const Eigen::Vector2d& xi, const Eigen::Vector2d& u0, const Eigen::Matrix2d& R_S,
                                       double t, CapturePointMemory& m) const {
  // The offset now, less what the pendulum alone has grown it by since the touch-down.
  const Eigen::Vector2d measured = R_S.transpose() * (xi - u0) / std::exp(omega_ * t);
  const Eigen::Vector2d loss = m.impact_plan_S - measured;
  const double excess = m.impact_length - def_.impact_length;
  const double modelled = m.impact_gain * std::max(0.0, excess);
  const double lateral = -m.impact_inward * loss.y();
  m.impact_pending = false;
  // A disturbed step (a push, a scuff) says nothing about the touch-down.
  if (std::abs(loss.x() - modelled) > def_.model_outlier || std::abs(lateral - m.impact_lateral) > def_.model_outlier)
    return;
  if (excess > 0.05) m.impact_gain += def_.impact_rate * (loss.x() / excess - m.impact_gain);
  m.impact_lateral += def_.impact_rate * (lateral - m.impact_lateral);
  m.impact_gain = std::clamp(m.impact_gain, 0.0, 1.0);
  m.impact_lateral = std::clamp(m.impact_lateral, -0.05, 0.05);
}

void CapturePointBalance::touchdown(const CharacterState& state, const Touchdown& t, BalanceMemory& memory) const {
  // The LIP's prediction of this touch-down from the step's start and the CoP
  // commanded, against the DCM measured: the error is what a CoP c off the
  // commanded one would have made, −c·(e^{ωT} − 1).
  CapturePointMemory& m = memory.capture_point;
  m.touch_active = false;  // a touch lasts its step
  if (!m.started || !(t.step_time > 0.05)) return;
  // The touch-down itself is learned from a moment later (learn_impact).
  const Eigen::Matrix2d R_old = rotation2(m.stance_yaw);
  m.impact_pending = true;
  m.impact_plan_S = m.offset_S;
  if (def_.turn_preview) {
    // Planned in the old stance's frame, measured in the new one's: on a turn they differ.
    const double new_yaw = heading_of(state.bodies[foot_body_[index_of(t.new_stance)]].q_WB);
    m.impact_plan_S = rotation2(wrap_angle(new_yaw - m.stance_yaw)).transpose() * m.offset_S;
  }
  m.impact_length = (R_old.transpose() * (t.p_WLanded - t.p_WOldStance).head<2>()).x();
  m.impact_inward = t.old_stance == Side::kLeft ? 1.0 : -1.0;
  const double grow = std::exp(omega_ * t.step_time);
  const Eigen::Vector2d xi = state.p_WCom.head<2>() + state.v_WCom.head<2>() / omega_;
  const Eigen::Vector2d measured = rotation2(m.stance_yaw).transpose() * (xi - m.u0_W);
  const Eigen::Vector2d predicted = grow * (m.step_start_dcm_S - m.cop_integral_S);
  const Eigen::Vector2d observed_bias = -(measured - predicted) / (grow - 1.0);
  Eigen::Vector2d& bias = m.cop_bias_S[index_of(t.old_stance)];
  if ((observed_bias - bias).cwiseAbs().maxCoeff() > def_.model_outlier) return;  // a disturbed step
  bias += def_.model_rate * (observed_bias - bias);
  bias = bias.cwiseMax(-def_.model_limit).cwiseMin(def_.model_limit);
}

}  // namespace soccerbiped
