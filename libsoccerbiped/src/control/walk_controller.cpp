#include "soccerbiped/control/walk_controller.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {
namespace {

// The checks that come before anything is bound.
WalkControllerDef validated(WalkControllerDef def, const CharacterModel& model, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw DataError(def.source, "dt", fmt::format("time step must be > 0, got {}", dt));
  if (def.joint_gains.size() != model.joints.size())
    throw DataError(def.source, "/gains", fmt::format("{} joint gains for a character with {} joints",
                                                      def.joint_gains.size(), model.joints.size()));
  return def;
}

}  // namespace

WalkController::WalkController(const CharacterModel& model, WalkControllerDef def, double dt)
    : model_(model),
      def_(validated(std::move(def), model, dt)),
      dt_(dt),
      legs_(find_leg_joints(model_, def_.source)),
      gait_(def_),
      targets_(model_, def_, legs_),
      servos_(model_, def_, legs_, dt_),
      fel_(model_, def_, legs_),
      steering_(def_.steering, dt_),
      balance_(make_balance_strategy(def_, model_, legs_, dt_)) {
  warnings_ = servos_.warnings();
  warnings_.insert(warnings_.end(), fel_.warnings().begin(), fel_.warnings().end());
}

WalkMemory WalkController::initial_memory() const {
  WalkMemory m;
  m.gait = gait_.initial_memory();
  m.fel = fel_.initial_memory();
  m.pose.resize(static_cast<int>(model_.joints.size()));
  return m;
}

void WalkController::compute(const CharacterState& state, const WalkCommand& command, WalkMemory& memory,
                             Eigen::Vector3d* tau_W) const {
  const double heading = heading_of(state.bodies[model_.root].q_WB);
  const HeadingFrames frames = steering_.update_heading(heading, command, memory.steering);
  steering_.desired_velocity(command, memory.steering);
  const BalanceInputs in = balance_inputs(state, command, frames, memory);

  const double scheduled = gait_.state(memory.gait).duration * steering_.duration_scale(command.speed);
  const double skill_scale = command.swing ? std::max(0.2, command.swing->duration_scale) : 1.0;
  const double duration = balance_->step_duration(in, scheduled, skill_scale, memory.balance);
  memory.gait.planned_step_time = duration;

  targets_.evaluate(memory.gait.state, *balance_, in, &memory.pose);
  if (command.swing) targets_.apply_skill(*command.swing, in.swing, &memory.pose);
  balance_->place_swing(in, memory.balance, &memory.pose);
  if (command.swing_gain_boost != 1.0) targets_.boost_swing_gains(command.swing_gain_boost, in.swing, &memory.pose);

  const FelTick fel =
      fel_.begin_tick(state, command, memory.gait.state, in.stance, in.phase, heading, frames.q_WC, dt_, memory.fel);
  memory.tracking_error_sq = track_joints(state, in, fel, memory, tau_W);
  hold_torso(state, command, in, fel, memory, tau_W);
  advance_gait(state, command, frames, duration, memory);
}

BalanceInputs WalkController::balance_inputs(const CharacterState& state, const WalkCommand& command,
                                             const HeadingFrames& frames, const WalkMemory& memory) const {
  const Side stance = memory.gait.stance;
  const Eigen::Vector3d& p_WAnkle = state.joints[legs_.ankle_of(stance)].anchor_W;
  return BalanceInputs{state,
                       command,
                       stance,
                       other(stance),
                       std::min(memory.gait.phase, 1.0),
                       memory.gait.step_time == 0.0,
                       memory.gait.step_time,
                       frames.q_WC,
                       frames.q_WCsw,
                       memory.steering.heading_reference,
                       p_WAnkle,
                       frames.q_WC.conjugate() * (state.p_WCom - p_WAnkle),
                       frames.q_WC.conjugate() * state.v_WCom,
                       memory.steering.v_des,
                       command.lateral_speed + memory.steering.lateral_correction};
}

double WalkController::track_joints(const CharacterState& state, const BalanceInputs& in, const FelTick& fel,
                                    WalkMemory& memory, Eigen::Vector3d* tau_W) const {
  double error_sq = 0.0;
  int tracked = 0;
  const int stance_hip = legs_.hip_of(in.stance);
  for (int j = 0; j < static_cast<int>(model_.joints.size()); ++j) {
    const ServoError e = servos_.error(j, state, memory.pose, in.q_WC, in.q_WCsw, in.swing);
    tau_W[j] = servos_.joint_torque(j, e, state.bodies[model_.joints[j].child].q_WB, memory.pose.gain_scale[j],
                                    memory.pose.strength[j]);
    // The stance hip's torque is the torso's (hold_torso): not tracked, not learned.
    if (j == stance_hip) continue;
    error_sq += e.e_W.squaredNorm();
    ++tracked;
    if (fel_.learns(j, in.stance)) fel_.apply(j, fel, memory.fel, &tau_W[j]);
  }
  // Feed-forward after learning: FEL learns what the feedback does, not this.
  for (int j = 0; j < static_cast<int>(model_.joints.size()); ++j) tau_W[j] += memory.pose.tau_ff_W[j];
  return tracked > 0 ? error_sq / tracked : 0.0;
}

void WalkController::hold_torso(const CharacterState& state, const WalkCommand& command, const BalanceInputs& in,
                                const FelTick& fel, WalkMemory& memory, Eigen::Vector3d* tau_W) const {
  const Eigen::Quaterniond q_WP_des = heading_rotation(memory.steering.heading_reference) * memory.pose.q_root_C;
  Eigen::Vector3d tau_root_W = servos_.root_torque(state.bodies[model_.root], q_WP_des, memory.pose.root_strength);
  if (fel_.enabled()) fel_.apply(static_cast<int>(model_.joints.size()), fel, memory.fel, &tau_root_W);
  const double f_st = std::max(0.0, state.foot_grf_W[index_of(in.stance)].z());
  const double f_sw = std::max(0.0, state.foot_grf_W[index_of(in.swing)].z());
  const bool torso_anyway = command.swing && command.swing->torso_without_load;
  if (f_st + f_sw > 1e-6 || torso_anyway) {
    const double stance_share = f_st + f_sw > 1e-6 ? f_st / (f_st + f_sw) : 1.0;
    servos_.torso_through_hips(state, tau_root_W, in.stance, stance_share, tau_W);
  }
}

void WalkController::advance_gait(const CharacterState& state, const WalkCommand& command,
                                  const HeadingFrames& frames, double duration, WalkMemory& memory) const {
  const double f_sw = std::max(0.0, state.foot_grf_W[index_of(other(memory.gait.stance))].z());
  // A commanded footstep or a kick waits for its touch-down.
  const bool wait = command.footstep_C || (command.swing && command.swing->wait_for_touchdown) ||
                    balance_->waits_for_touchdown();
  if (!gait_.advance(memory.gait, dt_, duration, f_sw, wait)) return;
  const GaitMemory& g = memory.gait;
  steering_.end_step(state, frames.heading, command, FinishedStep{g.steps_taken, g.step_time, g.p_WComStart, g.heading_start},
                     memory.steering);
  switch_stance(state, memory);
}

void WalkController::switch_stance(const CharacterState& state, WalkMemory& memory) const {
  GaitMemory& g = memory.gait;
  const Side old_stance = g.stance;
  const Side new_stance = gait_.next_stance(g);
  const double heading = heading_of(state.bodies[model_.root].q_WB);
  if (new_stance != old_stance) {
    g.last_footstep_W = state.joints[legs_.ankle_of(new_stance)].anchor_W;
    const Touchdown t{old_stance,  new_stance,         heading,
                      g.step_time, g.planned_step_time, g.last_footstep_W,
                      state.joints[legs_.ankle_of(old_stance)].anchor_W};
    balance_->touchdown(state, t, memory.balance);
    memory.balance.last_footstep_target_W = memory.balance.footstep_target_W;
    ++g.steps_taken;
  }
  if (fel_.enabled()) memory.fel.learner.flush();  // close the last bins of the finished state
  gait_.enter_next(g, new_stance, state.p_WCom, heading);
}

GaitStatus WalkController::status(const WalkMemory& m) const {
  GaitStatus s;
  s.stance = m.gait.stance;
  s.swing = other(m.gait.stance);
  s.state_index = m.gait.state;
  s.phase = m.gait.phase;
  s.steps_taken = m.gait.steps_taken;
  s.heading_reference = m.steering.heading_reference;
  s.desired_velocity = m.steering.v_des;
  s.planned_step_time = m.gait.planned_step_time;
  s.footstep_target_W = m.balance.footstep_target_W;
  s.last_footstep_target_W = m.balance.last_footstep_target_W;
  s.last_footstep_W = m.gait.last_footstep_W;
  return s;
}

}  // namespace soccerbiped
