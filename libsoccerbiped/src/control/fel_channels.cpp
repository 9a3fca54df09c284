#include "soccerbiped/control/fel_channels.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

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

// Mirror of an axial vector (a torque) across the sagittal x-z plane.
Eigen::Vector3d mirror_sagittal(const Eigen::Vector3d& t) { return {-t.x(), t.y(), -t.z()}; }

}  // namespace

FelChannels::FelChannels(const CharacterModel& model, const WalkControllerDef& def, const LegJoints& legs)
    : def_(def.fel),
      joints_(static_cast<int>(model.joints.size())),
      states_(static_cast<int>(def.states.size())),
      contact_force_(def.contact_force),
      legs_(legs) {
  const std::size_t nj = model.joints.size();
  mirror_joint_.resize(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    std::string name = model.joints[j].name;
    if (name.size() > 1 && (name[0] == 'l' || name[0] == 'r') && std::isupper(static_cast<unsigned char>(name[1])))
      name[0] = name[0] == 'l' ? 'r' : 'l';
    const int m = model.joint_index(name);
    mirror_joint_[j] = m >= 0 ? m : static_cast<int>(j);
  }
  // Channels: per context (plain or ball step), state and joint (+ the root);
  // then, ball-aware, one impact channel per joint (+ the root).
  impact_base_ = 2 * states_ * (joints_ + 1);
  may_learn_.assign(nj, true);
  for (std::size_t j = 0; j < nj; ++j) {
    const bool leg = legs_.in_leg[0][j] || legs_.in_leg[1][j];
    if (!def_.enabled || def_.min_gravity_ratio <= 0.0 || (leg && !def_.learn_swing_leg)) continue;
    // In the zero pose child axes are world axes: x and y tip the load over.
    const JointGainsDef& g = def.joint_gains[j];
    const double kp_tip = g.gains.kp * std::min(g.scale.x(), g.scale.y());
    const double k_gravity = gravity_stiffness(model, static_cast<int>(j), kGravity);
    if (kp_tip < def_.min_gravity_ratio * k_gravity) {
      may_learn_[j] = false;
      warnings_.push_back(fmt::format(
          "{}: FEL off on joint {}: its kp {:.0f} N·m/rad is below {} × the {:.0f} N·m/rad gravity stiffness "
          "of the load it holds up (fel.min_gravity_ratio); phase-indexed learning does not settle there",
          def.source, model.joints[j].name, kp_tip, def_.min_gravity_ratio, k_gravity));
    }
  }
}

FelMemory FelChannels::initial_memory() const {
  FelMemory m;
  if (!def_.enabled) return m;
  const int per_context = states_ * (joints_ + 1);
  const int channels = def_.ball_aware ? impact_base_ + joints_ + 1 : per_context;
  m.learner = FeedbackErrorLearner(channels, def_.bins, def_.rate);
  m.impact = BallImpactTracker(def_.impact_window, kMinImpulse);
  return m;
}

FelTick FelChannels::begin_tick(const CharacterState& state, const WalkCommand& command, int gait_state, Side stance,
                                double phase, double heading, const Eigen::Quaterniond& q_WC, double dt,
                                FelMemory& memory) const {
  FelTick t;
  t.state = gait_state;
  t.stance = stance;
  t.phase = phase;
  t.q_WC = q_WC;
  const bool ball_aware = def_.enabled && def_.ball_aware;
  t.context = ball_aware && command.ball_step ? 1 : 0;
  t.swing_foot_airborne = state.foot_grf_W[index_of(other(stance))].z() < contact_force_;
  t.steady = std::abs(wrap_angle(command.heading - heading)) <= def_.max_heading_error;
  // Ball-aware learning: the impulse of the foot–ball contact under way.
  if (ball_aware) {
    Eigen::Vector3d f_ball_W = Eigen::Vector3d::Zero();
    bool touching = false;
    for (const BodyState& b : state.bodies) {
      f_ball_W += b.contact.from_ball_W;
      touching |= b.contact.touches_ball;
    }
    memory.impact.update(touching, f_ball_W, dt);
  }
  t.in_impact = ball_aware && memory.impact.active();
  t.impulse = memory.impact.impulse();
  t.impact_phase = memory.impact.phase();
  return t;
}

bool FelChannels::learns(int j, Side stance) const {
  // The stance leg pushes against the ground and its stops: its errors need
  // not vanish (a flat foot cannot reach a toe-down target, the straight
  // knee rests on its stop), so learning there would only wind up.
  return def_.enabled && may_learn_[j] && !legs_.in_leg[index_of(stance)][j] &&
         (def_.learn_swing_leg || !legs_.in_leg[index_of(other(stance))][j]);
}

int FelChannels::role(int j, Side stance) const {
  return j == joints_ ? joints_ : (stance == Side::kRight ? mirror_joint_[j] : j);
}

int FelChannels::channel(int j, const FelTick& t) const {
  return (t.context * states_ + t.state) * (joints_ + 1) + role(j, t.stance);
}

void FelChannels::apply(int j, const FelTick& t, FelMemory& memory, Eigen::Vector3d* tau_W) const {
  // Tables are kept in the heading frame in left-stance form, so both legs share one.
  const bool right = t.stance == Side::kRight;
  const int ch = channel(j, t);
  Eigen::Vector3d fb_C = t.q_WC.conjugate() * *tau_W;
  if (right) fb_C = mirror_sagittal(fb_C);
  Eigen::Vector3d ff_C = memory.learner.feedforward(ch, t.phase);
  // The swing leg learns only in the air: once its foot is down, its errors
  // are the ground's doing, as in the stance leg.
  const bool torso = j == joints_;
  const bool may_observe =
      t.steady && (torso ? def_.learn_torso : (!legs_.in_leg[index_of(other(t.stance))][j] || t.swing_foot_airborne));
  if (t.in_impact) {
    // After an impact the feedback is the impact's: learn it per N·s over
    // the time since contact, and leave the phase tables ball-free.
    const int ich = impact_base_ + role(j, t.stance);
    ff_C += t.impulse * memory.learner.feedforward(ich, t.impact_phase);
    if (may_observe) memory.learner.observe(ich, t.impact_phase, fb_C / t.impulse);
  } else if (may_observe) {
    memory.learner.observe(ch, t.phase, fb_C);
  }
  if (right) ff_C = mirror_sagittal(ff_C);
  *tau_W += t.q_WC * ff_C;
}

}  // namespace soccerbiped
