#include "soccerbiped/control/walk_controller.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/model/kinematics.hpp"

namespace soccerbiped {
namespace {

// WorldConfig's default gravity [m/s²]: the FEL stiffness margin needs no more.
constexpr double kGravity = 9.8;

// Below this impulse [N·s] a ball contact (a graze, or its first instant) is
// not an impact: dividing its feedback by so small a number would only add noise.
// A tap takes 0.7–1.2 N·s (measured, default ball).
constexpr double kMinImpulse = 0.1;

// The joint a SWING_/STANCE_ name means in a stance, or the name itself.
std::string resolve_joint_name(const std::string& name, Side stance) {
  const char* stance_prefix = stance == Side::kLeft ? "l" : "r";
  const char* swing_prefix = stance == Side::kLeft ? "r" : "l";
  if (name.rfind("SWING_", 0) == 0) return swing_prefix + name.substr(6);
  if (name.rfind("STANCE_", 0) == 0) return stance_prefix + name.substr(7);
  return name;
}

// Mirror of an axial vector (a torque) across the sagittal x-z plane.
Eigen::Vector3d mirror_sagittal(const Eigen::Vector3d& t) { return {-t.x(), t.y(), -t.z()}; }

double interpolate_schedule(const std::vector<SpeedPoint>& s, double speed, double SpeedPoint::*field,
                            double fallback) {
  if (s.empty()) return fallback;
  if (speed <= s.front().speed) return s.front().*field;
  if (speed >= s.back().speed) return s.back().*field;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (speed <= s[i].speed) {
      const double u = (speed - s[i - 1].speed) / (s[i].speed - s[i - 1].speed);
      return (1 - u) * s[i - 1].*field + u * s[i].*field;
    }
  }
  return s.back().*field;
}

}  // namespace

WalkController::WalkController(const CharacterModel& model, WalkControllerDef def, double dt)
    : model_(model), def_(std::move(def)), dt_(dt) {
  if (!(dt_ > 0.0) || !std::isfinite(dt_))
    throw DataError(def_.source, "dt", fmt::format("time step must be > 0, got {}", dt_));
  bind(model_);
  state_ = def_.start_state;
  stance_ = def_.start_stance;
  speed_correction_ = 0.0;
}

void WalkController::bind(const CharacterModel& model) {
  const std::size_t nj = model.joints.size();
  if (def_.joint_gains.size() != nj)
    throw DataError(def_.source, "/gains",
                    fmt::format("{} joint gains for a character with {} joints", def_.joint_gains.size(), nj));
  joint_of_.resize(def_.states.size());
  for (std::size_t s = 0; s < def_.states.size(); ++s) {
    for (int side = 0; side < 2; ++side) {
      auto& out = joint_of_[s][side];
      for (std::size_t t = 0; t < def_.states[s].trajectories.size(); ++t) {
        const std::string& name = def_.states[s].trajectories[t].joint;
        if (name == "root") {
          out.push_back(-1);
          continue;
        }
        const std::string resolved = resolve_joint_name(name, static_cast<Side>(side));
        const int j = model.joint_index(resolved);
        if (j < 0)
          throw DataError(def_.source, fmt::format("/states/{}/trajectories/{}/joint", s, t),
                          fmt::format("'{}' names joint '{}', which character '{}' lacks", name,
                                      resolved, model.name));
        out.push_back(j);
      }
    }
  }
  for (int side = 0; side < 2; ++side) {
    const char* p = side == 0 ? "l" : "r";
    hip_[side] = model.joint_index(std::string(p) + "Hip");
    knee_[side] = model.joint_index(std::string(p) + "Knee");
    ankle_[side] = model.joint_index(std::string(p) + "Ankle");
    if (hip_[side] < 0 || knee_[side] < 0 || ankle_[side] < 0)
      throw DataError(def_.source, "/", fmt::format("character '{}' needs joints {}Hip, {}Knee and {}Ankle",
                                                    model.name, p, p, p));
    leg_[side] = leg_geometry(model, hip_[side], knee_[side], ankle_[side]);
    if (model.joints[hip_[side]].parent != model.root)
      throw DataError(def_.source, "/", fmt::format("{}Hip must connect a leg to the root body", p));
  }
  for (std::size_t j = 0; j < nj; ++j)
    if (model.joints[j].parent == model.root) root_children_.push_back(static_cast<int>(j));

  // Inertia of each child about its joint pivot, per child axis: the mass a
  // joint servo accelerates when the rest of the body is still.
  pivot_inertia_C_.resize(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    const BodyDef& c = model.bodies[model.joints[j].child];
    const Eigen::Vector3d r = model.joints[j].anchor_C;
    for (int k = 0; k < 3; ++k)
      pivot_inertia_C_[j][k] = c.inertia_B[k] + c.mass * (r.squaredNorm() - r[k] * r[k]);
    if (def_.pd_mode == PdMode::kExplicit) {
      // Check each axis the joint can move about, with that axis's scale.
      const JointDef& joint = model.joints[j];
      const JointGainsDef& g = def_.joint_gains[j];
      for (int k = 0; k < joint.dof(); ++k) {
        const Eigen::Vector3d a = joint.axes[k].cwiseAbs();
        const double inertia = a.cwiseProduct(a).dot(pivot_inertia_C_[j]);
        const double kd = g.gains.kd * a.dot(g.scale) / a.sum();
        const double ratio = kd * dt_ / inertia;
        if (ratio > 1.0) {
          warnings_.push_back(fmt::format(
              "{}: joint {} axis {}: kd·dt/I = {:.2f} at dt = {} s: the explicit PD {}; use kd below {:.1f} "
              "or \"pd_mode\": \"stable\"",
              def_.source, joint.name, k, ratio, dt_, ratio >= 2.0 ? "is unstable" : "rings",
              inertia / dt_ / std::max(1e-9, a.dot(g.scale) / a.sum())));
          break;
        }
      }
    }
  }
  // Joints of each leg: the hip and every joint below it.
  for (int side = 0; side < 2; ++side) {
    stance_leg_[side].assign(nj, false);
    std::vector<bool> in_leg(model.bodies.size(), false);
    in_leg[model.joints[hip_[side]].child] = true;
    for (std::size_t j = 0; j < nj; ++j) {
      if (static_cast<int>(j) == hip_[side] || in_leg[model.joints[j].parent]) {
        stance_leg_[side][j] = true;
        in_leg[model.joints[j].child] = true;
      }
    }
  }
  mirror_joint_.resize(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    std::string name = model.joints[j].name;
    if (name.size() > 1 && (name[0] == 'l' || name[0] == 'r') && std::isupper(static_cast<unsigned char>(name[1])))
      name[0] = name[0] == 'l' ? 'r' : 'l';
    const int m = model.joint_index(name);
    mirror_joint_[j] = m >= 0 ? m : static_cast<int>(j);
  }
  if (def_.fel.enabled) {
    // Channels: per context (plain or ball step), state and joint (+ the root);
    // then, ball-aware, one impact channel per joint (+ the root).
    const int per_context = static_cast<int>(def_.states.size() * (nj + 1));
    fel_impact_base_ = 2 * per_context;
    const int channels = def_.fel.ball_aware ? fel_impact_base_ + static_cast<int>(nj) + 1 : per_context;
    fel_ = FeedbackErrorLearner(channels, def_.fel.bins, def_.fel.rate);
    impact_ = BallImpactTracker(def_.fel.impact_window, kMinImpulse);
  }
  fel_may_learn_.assign(nj, true);
  for (std::size_t j = 0; j < nj; ++j) {
    const bool leg = stance_leg_[0][j] || stance_leg_[1][j];
    if (!def_.fel.enabled || def_.fel.min_gravity_ratio <= 0.0 || (leg && !def_.fel.learn_swing_leg)) continue;
    // In the zero pose child axes are world axes: x and y tip the load over.
    const JointGainsDef& g = def_.joint_gains[j];
    const double kp_tip = g.gains.kp * std::min(g.scale.x(), g.scale.y());
    const double k_gravity = gravity_stiffness(model, static_cast<int>(j), kGravity);
    if (kp_tip < def_.fel.min_gravity_ratio * k_gravity) {
      fel_may_learn_[j] = false;
      warnings_.push_back(fmt::format(
          "{}: FEL off on joint {}: its kp {:.0f} N·m/rad is below {} × the {:.0f} N·m/rad gravity stiffness "
          "of the load it holds up (fel.min_gravity_ratio); phase-indexed learning does not settle there",
          def_.source, model.joints[j].name, kp_tip, def_.fel.min_gravity_ratio, k_gravity));
    }
  }
  character_frame_.assign(nj, false);
  target_.assign(nj, Eigen::Quaterniond::Identity());
  strength_.assign(nj, 1.0);
}

double WalkController::schedule_duration_scale(double speed) const {
  return interpolate_schedule(def_.steering.schedule, speed, &SpeedPoint::duration_scale, 1.0);
}

double WalkController::schedule_v_des(double speed) const {
  return interpolate_schedule(def_.steering.schedule, speed, &SpeedPoint::v_des, speed);
}

void WalkController::compute(const CharacterState& state, const WalkCommand& command,
                             Eigen::Vector3d* tau_W) {
  const CharacterModel& m = model_;
  const GaitStateDef& gs = def_.states[state_];
  const int st = static_cast<int>(stance_);
  const int sw = 1 - st;
  const BodyState& pelvis = state.bodies[m.root];

  // Heading: the reference turns toward the command at a bounded rate.
  const double heading = heading_of(pelvis.q_WB);
  if (!heading_initialised_) {
    heading_ref_ = heading;
    heading_initialised_ = true;
  }
  const double max_turn = def_.steering.heading_rate * dt_;
  heading_ref_ = wrap_angle(heading_ref_ + std::clamp(wrap_angle(command.heading - heading_ref_), -max_turn, max_turn));
  const Eigen::Quaterniond q_WC = heading_rotation(heading);
  const double lead = std::clamp(wrap_angle(heading_ref_ - heading), -def_.steering.swing_frame_lead,
                                 def_.steering.swing_frame_lead);
  const Eigen::Quaterniond q_WCsw = heading_rotation(heading + lead);

  // Speed: schedule feed-forward plus the per-step correction.
  v_des_ = schedule_v_des(command.speed) + speed_correction_;
  // A commanded footstep sets this step's time at its start: the COM covers
  // about v·T, and the foot lands where the feedback puts it ahead of the COM.
  const double scheduled = gs.duration * schedule_duration_scale(command.speed);
  const bool step_start = step_time_ == 0.0;
  double step_d0 = 0.0, step_v0 = 0.0;  // COM ahead of the stance ankle, and its speed, at the start [m, m/s]
  if (step_start) {
    const Eigen::Vector3d forward_W = q_WCsw * Eigen::Vector3d::UnitX();
    step_d0 = (state.p_WCom - state.joints[ankle_[st]].anchor_W).dot(forward_W);
    step_v0 = std::max(0.2, state.v_WCom.dot(forward_W));
    footstep_time_scale_ = 1.0;
    if (command.footstep_C) {
      const double needed =
          (command.footstep_C->x() + footstep_length_bias_ - step_d0 - landing_lead_[sw]) / step_v0;
      footstep_time_scale_ = std::clamp(needed / (scheduled * contact_time_ratio_), def_.footstep.time_scale_min,
                                        def_.footstep.time_scale_max);
    }
  }
  const double duration =
      scheduled * (command.swing ? std::max(0.2, command.swing->duration_scale) : 1.0) * footstep_time_scale_;
  if (step_start) predicted_step_length_ = step_d0 + step_v0 * duration * contact_time_ratio_ + landing_lead_[sw];
  planned_step_time_ = duration;

  // Balance feedback inputs in the character frame.
  const Eigen::Vector3d d_C = q_WC.conjugate() * (state.p_WCom - state.joints[ankle_[st]].anchor_W);
  const Eigen::Vector3d v_C = q_WC.conjugate() * state.v_WCom;
  const double phi = std::min(phase_, 1.0);

  // Targets: identity relative to the parent unless a trajectory says otherwise.
  std::fill(character_frame_.begin(), character_frame_.end(), false);
  std::fill(target_.begin(), target_.end(), Eigen::Quaterniond::Identity());
  std::fill(strength_.begin(), strength_.end(), 1.0);
  Eigen::Quaterniond q_root_C = Eigen::Quaterniond::Identity();
  double root_strength = 1.0;
  for (std::size_t t = 0; t < gs.trajectories.size(); ++t) {
    const TrajectoryDef& traj = gs.trajectories[t];
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (const ComponentDef& c : traj.components) {
      double angle = c.angle.evaluate(phi);
      if (c.mirror && stance_ == Side::kRight) angle = -angle;
      const BalanceFeedbackDef& f = c.feedback;
      if (f.plane != BalanceFeedbackDef::Plane::kNone) {
        const int axis = f.plane == BalanceFeedbackDef::Plane::kSagittal ? 0 : 1;
        const double v_ref = !f.relative_to_desired_velocity ? 0.0
                             : axis == 0                     ? v_des_
                                                             : command.lateral_speed + lateral_correction_;
        angle += f.cd * std::clamp(d_C[axis], -f.d_limit, f.d_limit) +
                 f.cv * std::clamp(v_C[axis] - v_ref, -f.v_limit, f.v_limit);
      }
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, c.axis));
    }
    const double strength = traj.strength.empty() ? 1.0 : traj.strength.evaluate(phi);
    const int j = joint_of_[state_][st][t];
    if (j < 0) {
      q_root_C = q;
      root_strength = strength;
    } else {
      target_[j] = q;
      character_frame_[j] = traj.frame == TrajectoryDef::Frame::kCharacter;
      strength_[j] = strength;
    }
  }

  // A skill's changes to this swing, on top of the walking targets.
  if (command.swing) {
    const SwingAdjust& a = *command.swing;
    Eigen::Quaterniond& hip = target_[hip_[sw]];
    // About the heading frame's axes (the target is in that frame): a roll
    // applied after the flexion would twist a raised leg instead of moving its foot sideways.
    hip = Eigen::Quaterniond(Eigen::AngleAxisd(a.hip_roll, Eigen::Vector3d::UnitX())) *
          Eigen::Quaterniond(Eigen::AngleAxisd(a.hip_pitch, Eigen::Vector3d::UnitY())) * hip;
    Eigen::Quaterniond& knee = target_[knee_[sw]];
    double knee_angle = 2.0 * std::atan2(knee.y(), knee.w()) + a.knee;
    if (a.knee_max) knee_angle = std::min(knee_angle, *a.knee_max);
    knee = Eigen::Quaterniond(Eigen::AngleAxisd(knee_angle, Eigen::Vector3d::UnitY()));
  }

  // A commanded footstep: the learned width bias rolls the swing hip outward
  // (about the heading frame's x axis, as a skill's roll is applied).
  footstep_target_W_.reset();
  if (command.footstep_C) {
    footstep_target_W_ = state.joints[ankle_[st]].anchor_W +
                         q_WCsw * Eigen::Vector3d(command.footstep_C->x(), command.footstep_C->y(), 0.0);
    const double outward = stance_ == Side::kLeft ? -1.0 : 1.0;  // +y for a left swing
    const double leg_length = leg_[sw].thigh + leg_[sw].shank_S.norm();
    Eigen::Quaterniond& hip = target_[hip_[sw]];
    hip = Eigen::Quaterniond(Eigen::AngleAxisd(outward * footstep_width_bias_ / leg_length, Eigen::Vector3d::UnitX())) * hip;
  }

  // Joint servos (plus learned feed-forward, kept in the character frame in
  // left-stance form so both legs share one table).
  const bool fel_on = def_.fel.enabled;
  const int nj = static_cast<int>(m.joints.size());
  const bool right = stance_ == Side::kRight;
  const bool ball_aware = fel_on && def_.fel.ball_aware;
  const int context = ball_aware && command.ball_step ? 1 : 0;
  auto role = [&](int j) { return j == nj ? nj : (right ? mirror_joint_[j] : j); };
  auto fel_channel = [&](int j) {
    return (context * static_cast<int>(def_.states.size()) + state_) * (nj + 1) + role(j);
  };
  const bool swing_foot_airborne = state.foot_grf_W[sw].z() < def_.contact_force;
  const bool steady = std::abs(wrap_angle(command.heading - heading)) <= def_.fel.max_heading_error;
  // Ball-aware learning: the impulse of the foot–ball contact under way.
  if (ball_aware) {
    Eigen::Vector3d f_ball_W = Eigen::Vector3d::Zero();
    bool touching = false;
    for (const BodyState& b : state.bodies) {
      f_ball_W += b.contact.from_ball_W;
      touching |= b.contact.touches_ball;
    }
    impact_.update(touching, f_ball_W, dt_);
  }
  const bool in_impact = ball_aware && impact_.active();
  const double impulse_Ns = impact_.impulse();
  const double impact_phase = impact_.phase();
  auto apply_fel = [&](int j, Eigen::Vector3d* tau) {
    const int ch = fel_channel(j);
    Eigen::Vector3d fb_C = q_WC.conjugate() * *tau;
    if (right) fb_C = mirror_sagittal(fb_C);
    Eigen::Vector3d ff_C = fel_.feedforward(ch, phi);
    // The swing leg learns only in the air: once its foot is down, its errors
    // are the ground's doing, as in the stance leg.
    const bool may_observe = steady && (j == nj || !stance_leg_[sw][j] || swing_foot_airborne);
    if (in_impact) {
      // After an impact the feedback is the impact's: learn it per N·s over
      // the time since contact, and leave the phase tables ball-free.
      const int ich = fel_impact_base_ + role(j);
      ff_C += impulse_Ns * fel_.feedforward(ich, impact_phase);
      if (may_observe) fel_.observe(ich, impact_phase, fb_C / impulse_Ns);
    } else if (may_observe) {
      fel_.observe(ch, phi, fb_C);
    }
    if (right) ff_C = mirror_sagittal(ff_C);
    *tau += q_WC * ff_C;
  };
  double error_sq = 0.0;
  int tracked = 0;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const JointDef& joint = m.joints[j];
    const BodyState& parent = state.bodies[joint.parent];
    const BodyState& child = state.bodies[joint.child];
    JointGainsDef g = def_.joint_gains[j];
    if (command.swing) {
      if (command.swing->hip_gains && static_cast<int>(j) == hip_[sw]) g.gains = *command.swing->hip_gains;
      if (command.swing->knee_gains && static_cast<int>(j) == knee_[sw]) g.gains = *command.swing->knee_gains;
    }
    Eigen::Vector3d e_W, w_W;  // orientation error and relative angular velocity, W
    if (character_frame_[j]) {
      const bool swing_leg = m.bodies[joint.child].foot == (sw == 0 ? FootSide::kLeft : FootSide::kRight) ||
                             static_cast<int>(j) == hip_[sw];
      const Eigen::Quaterniond q_des_W = (swing_leg ? q_WCsw : q_WC) * target_[j];
      e_W = rotation_error(child.q_WB, q_des_W);
      w_W = child.w_WB;  // the heading frame turns slowly: treat it as still
    } else {
      e_W = parent.q_WB * rotation_error(state.joints[j].q_PC, target_[j]);
      w_W = child.w_WB - parent.w_WB;
    }
    // Scale and limit in the child frame.
    const Eigen::Vector3d e_C = child.q_WB.conjugate() * e_W;
    const Eigen::Vector3d w_C = child.q_WB.conjugate() * w_W;
    Eigen::Vector3d tau_C;
    for (int k = 0; k < 3; ++k) {
      tau_C[k] = def_.pd_mode == PdMode::kStable
                     ? stable_pd_axis(g.gains, e_C[k], w_C[k], 0.0, pivot_inertia_C_[j][k], dt_)
                     : g.gains.kp * e_C[k] - g.gains.kd * w_C[k];
      const double limit = joint.torque_limit[0] * g.scale[k];
      tau_C[k] = std::clamp(tau_C[k] * g.scale[k] * strength_[j], -limit, limit);
    }
    tau_W[j] = child.q_WB * tau_C;
    if (static_cast<int>(j) != hip_[st]) {
      error_sq += e_W.squaredNorm();
      ++tracked;
      // The stance leg pushes against the ground and its stops: its errors need
      // not vanish (a flat foot cannot reach a toe-down target, the straight
      // knee rests on its stop), so learning there would only wind up.
      if (fel_on && fel_may_learn_[j] && !stance_leg_[st][j] && (def_.fel.learn_swing_leg || !stance_leg_[sw][j]))
        apply_fel(static_cast<int>(j), &tau_W[j]);
    }
  }
  tracking_error_sq_ = tracked > 0 ? error_sq / tracked : 0.0;

  // Virtual torso PD on the pelvis, realised through the hips.
  const Eigen::Quaterniond q_root_des_W = heading_rotation(heading_ref_) * q_root_C;
  const Eigen::Vector3d e_root_P = pelvis.q_WB.conjugate() * rotation_error(pelvis.q_WB, q_root_des_W);
  const Eigen::Vector3d w_root_P = pelvis.q_WB.conjugate() * pelvis.w_WB;
  Eigen::Vector3d tau_root_P;
  for (int k = 0; k < 3; ++k)
    tau_root_P[k] = root_strength * def_.root_gains.scale[k] *
                    (def_.root_gains.gains.kp * e_root_P[k] - def_.root_gains.gains.kd * w_root_P[k]);
  Eigen::Vector3d tau_root_W = pelvis.q_WB * tau_root_P;
  if (fel_on) apply_fel(nj, &tau_root_W);
  const double f_st = std::max(0.0, state.foot_grf_W[st].z());
  const double f_sw = std::max(0.0, state.foot_grf_W[sw].z());
  const bool torso_anyway = command.swing && command.swing->torso_without_load;
  if (f_st + f_sw > 1e-6 || torso_anyway) {
    // The pelvis feels −Σ τ of its child joints; make that sum equal τ_root.
    Eigen::Vector3d makeup = -tau_root_W;
    for (int j : root_children_) makeup -= tau_W[j];
    const double r = f_st + f_sw > 1e-6 ? f_st / (f_st + f_sw) : 1.0;
    tau_W[hip_[st]] += r * makeup;
    tau_W[hip_[sw]] += (1.0 - r) * makeup;
    for (int side = 0; side < 2; ++side) {
      const int j = hip_[side];
      const BodyState& thigh = state.bodies[m.joints[j].child];
      Eigen::Vector3d t_C = thigh.q_WB.conjugate() * tau_W[j];
      const double limit = m.joints[j].torque_limit[0];
      t_C = t_C.cwiseMax(-limit).cwiseMin(limit);
      tau_W[j] = thigh.q_WB * t_C;
    }
  }

  // Advance the gait.
  phase_ += dt_ / duration;
  step_time_ += dt_;
  const bool touched = gs.transition == GaitStateDef::Transition::kFootContact && phase_ > gs.min_phase &&
                       f_sw > def_.contact_force;
  // A commanded footstep waits for its touch-down (up to 1.5 T): switching onto
  // a foot still in the air is a fall.
  const bool wait = command.footstep_C || (command.swing && command.swing->wait_for_touchdown);
  const double timeout = wait && gs.transition == GaitStateDef::Transition::kFootContact ? 1.5 : 1.0;
  if (touched || phase_ >= timeout) {
    // Speed correction from the step just finished (after the start-up steps).
    if (steps_taken_ >= 2 && step_time_ > 0.0) {
      // Judge the step along where the pelvis faces: measured along the
      // reference, a walker that lags a fast heading change would see "too
      // slow" and speed up, which makes turning harder still.
      const double facing = heading_of(state.bodies[m.root].q_WB);
      const Eigen::Vector3d forward_W = heading_rotation(facing) * Eigen::Vector3d::UnitX();
      const double measured = (state.p_WCom - step_start_com_W_).dot(forward_W) / step_time_;
      speed_correction_ = std::clamp(speed_correction_ + def_.steering.speed_gain * (command.speed - measured),
                                     -def_.steering.speed_correction_limit, def_.steering.speed_correction_limit);
      // Sideways: the same per-step correction. Left and right steps move the
      // COM oppositely, so judge the pair: average this step with the last.
      const Eigen::Vector3d left_W = heading_rotation(facing) * Eigen::Vector3d::UnitY();
      const double lateral = (state.p_WCom - step_start_com_W_).dot(left_W) / step_time_;
      const double pair = 0.5 * (lateral + last_step_lateral_);
      last_step_lateral_ = lateral;
      // While turning, the COM path curves away from the heading: that is no
      // sideways error, and integrating it would make the walker drift sideways
      // once the turn ends. Hold the correction and let it fade.
      const bool turning = std::abs(wrap_angle(facing - step_start_heading_)) > 0.12;
      if (turning)
        lateral_correction_ *= 0.5;
      // Footsteps are placed relative to the stance foot, so a sideways drift
      // would show in every one of them: hold the sideways speed at zero then too.
      else if (command.lateral_speed != 0.0 || lateral_correction_ != 0.0 || command.footstep_C)
        lateral_correction_ = std::clamp(lateral_correction_ + def_.steering.lateral_gain * (command.lateral_speed - pair),
                                         -def_.steering.lateral_correction_limit, def_.steering.lateral_correction_limit);
    }
    switch_stance(state);
  }
}

void WalkController::learn_landing(const CharacterState& state, Side old_stance) {
  // Learned from every step, footstep or not, so the first request finds them ready.
  constexpr double kLeadRate = 0.5;          // per step
  constexpr double kContactRatioRate = 0.3;  // per step
  const Eigen::Quaterniond q_WC = heading_rotation(heading_of(state.bodies[model_.root].q_WB));
  const Eigen::Vector3d forward_W = q_WC * Eigen::Vector3d::UnitX();
  const int s_new = static_cast<int>(stance_);
  const double lead = (last_footstep_W_ - state.p_WCom).dot(forward_W);
  landing_lead_[s_new] += kLeadRate * (lead - landing_lead_[s_new]);
  if (planned_step_time_ > 0.0 && step_time_ > 0.0)
    contact_time_ratio_ +=
        kContactRatioRate * (std::clamp(step_time_ / planned_step_time_, 0.5, 1.5) - contact_time_ratio_);
  // The timing model's error, low-passed: learned on plain steps too, so a
  // first request is timed as well as the tenth.
  const FootstepDef& f = def_.footstep;
  const double length = (last_footstep_W_ - state.joints[ankle_[static_cast<int>(old_stance)]].anchor_W).dot(forward_W);
  footstep_length_bias_ =
      std::clamp(footstep_length_bias_ + f.length_rate * (predicted_step_length_ - length - footstep_length_bias_),
                 -f.length_bias_limit, f.length_bias_limit);
  if (!footstep_target_W_) return;
  // The width: a per-step integrator of the sideways miss.
  const Eigen::Vector3d miss_C = q_WC.conjugate() * (*footstep_target_W_ - last_footstep_W_);
  const double outward = old_stance == Side::kLeft ? -1.0 : 1.0;  // of the foot that landed: −y for the right
  footstep_width_bias_ =
      std::clamp(footstep_width_bias_ + f.width_gain * outward * miss_C.y(), -f.width_bias_limit, f.width_bias_limit);
}

void WalkController::switch_stance(const CharacterState& state) {
  const GaitStateDef& gs = def_.states[state_];
  const Side old = stance_;
  switch (gs.stance) {
    case GaitStateDef::StanceRule::kReverse: stance_ = other(stance_); break;
    case GaitStateDef::StanceRule::kSame: break;
    case GaitStateDef::StanceRule::kLeft: stance_ = Side::kLeft; break;
    case GaitStateDef::StanceRule::kRight: stance_ = Side::kRight; break;
  }
  if (stance_ != old) {
    last_footstep_W_ = state.joints[ankle_[static_cast<int>(stance_)]].anchor_W;
    learn_landing(state, old);
    last_footstep_target_W_ = footstep_target_W_;
    ++steps_taken_;
  }
  if (def_.fel.enabled) fel_.flush();  // close the last bins of the finished state
  state_ = gs.next;
  phase_ = 0.0;
  step_time_ = 0.0;
  step_start_com_W_ = state.p_WCom;
  step_start_heading_ = heading_of(state.bodies[model_.root].q_WB);
}

}  // namespace soccerbiped
