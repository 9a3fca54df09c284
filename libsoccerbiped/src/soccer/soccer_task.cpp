#include "soccerbiped/soccer/soccer_task.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {

const char* to_string(TaskPhase phase) {
  switch (phase) {
    case TaskPhase::kApproach: return "approach";
    case TaskPhase::kDribble: return "dribble";
    case TaskPhase::kKick: return "kick";
    case TaskPhase::kRecover: return "recover";
    case TaskPhase::kDone: return "done";
  }
  return "?";
}

SoccerTask::SoccerTask(const CharacterModel& model, SoccerControllerDef def, SoccerSkill skill,
                       const BallParams& ball, const Eigen::Vector2d& target_W, std::optional<double> kick_distance)
    : model_(model),
      def_(std::move(def)),
      skill_(skill),
      ball_(ball),
      target_W_(target_W),
      kick_distance_(kick_distance),
      legs_(find_leg_joints(model, "soccer task")),
      approach_ctl_(def_.approach, ball),
      kick_(def_.kick),
      footsteps_(def_.footstep_dribble, def_.footstep_kick, ball),
      step_length_(def_.kick.initial_step_length) {
  for (int b = 0; b < static_cast<int>(model_.bodies.size()); ++b) {
    const FootSide f = model_.bodies[b].foot;
    if (f == FootSide::kNone) continue;
    const int side = f == FootSide::kLeft ? 0 : 1;
    leg_bodies_[side].push_back(b);
    // The toes are the foot body that hangs off another foot body.
    for (const JointDef& j : model_.joints)
      if (j.child == b && model_.bodies[j.parent].foot == f) toe_body_[side] = b;
    // The shank above the foot belongs to the leg too.
    for (const JointDef& j : model_.joints)
      if (j.child == b && model_.bodies[j.parent].foot == FootSide::kNone) leg_bodies_[side].push_back(j.parent);
  }
  for (int side = 0; side < 2; ++side)
    if (toe_body_[side] < 0 && !leg_bodies_[side].empty()) toe_body_[side] = leg_bodies_[side].front();
}

double SoccerTask::lane_offset() const { return def_.approach.lane_offset; }

bool SoccerTask::leg_touches_ball(const CharacterState& s, Side leg) const {
  for (int b : leg_bodies_[static_cast<int>(leg)])
    if (s.bodies[b].contact.touches_ball) return true;
  return false;
}

Side SoccerTask::kick_leg(const ApproachOutput& a, const CharacterState& s) const {
  if (def_.kick.leg == KickLeg::kLeft) return Side::kLeft;
  if (def_.kick.leg == KickLeg::kRight) return Side::kRight;
  // auto: the foot whose lane is nearer the ball.
  const Eigen::Vector2d n(-a.line_W.y(), a.line_W.x());
  auto lane_error = [&](Side side) {
    return std::abs((a.aim_ball_W - s.joints[legs_.ankle_of(side)].anchor_W.head<2>()).dot(n));
  };
  return lane_error(Side::kLeft) < lane_error(Side::kRight) ? Side::kLeft : Side::kRight;
}

WalkCommand SoccerTask::update(const CharacterState& s, const BallState& ball, const GaitStatus& walk) {
  retarget(s, ball);
  if (walk.steps_taken != last_steps_) on_touchdown(s, ball, walk);
  // The swing foot's lateral direction: left of the heading the walk steers to.
  const Eigen::Vector2d left(-std::sin(walk.heading_reference), std::cos(walk.heading_reference));
  observe_contact(s, ball, walk, left);
  if (footstep_plans()) observe_touch(s, ball, walk);
  update_dribble_phase();
  if (phase_ == TaskPhase::kDone && !done_heading_) done_heading_ = walk.heading_reference;
  return command(s, ball, walk, left);
}

void SoccerTask::retarget(const CharacterState& s, const BallState& ball) {
  const Eigen::Vector2d p_com = s.p_WCom.head<2>();
  const double heading = heading_of(s.bodies[model_.root].q_WB);
  // Re-aim while going for the ball; hold the aim while dribbling, where a
  // target that followed the walker's line would let the dribble wander.
  if (mouth_ && skill_ == SoccerSkill::kDribble && def_.dribble.aim_in_mouth && phase_ != TaskPhase::kDribble) {
    target_W_ = aim_point(*mouth_, p_com, ball.p_WBl.head<2>());
  }
  approach_ = approach_ctl_.update(p_com, s.v_WCom.head<2>(), heading, ball.p_WBl.head<2>(), ball.v_WBl.head<2>(),
                                   target_W_, lane_offset(), phase_ != TaskPhase::kDribble,
                                   phase_ == TaskPhase::kApproach);
}

void SoccerTask::on_touchdown(const CharacterState& s, const BallState& ball, const GaitStatus& walk) {
  const bool first = last_steps_ < 0;
  last_steps_ = walk.steps_taken;
  tap_this_step_ = false;
  advance_after_step(ball, walk);
  stride_scale_ = 1.0;
  const double next_step = next_step_length(s, walk);
  if (footstep_plans()) {
    if (footstep_kick()) advance_footstep_kick(ball);
    dribble_step_.reset();
    // The first steps are the walk's own, straight on: a plan entered from a standing start falls.
    const bool planning = phase_ == TaskPhase::kDribble || (footstep_kick() && phase_ == TaskPhase::kApproach);
    if (!first && planning && walk.steps_taken >= def_.footstep_dribble.entry_steps) plan_dribble_step(s, ball, walk);
    return;
  }
  if (!first && phase_ != TaskPhase::kDone && phase_ != TaskPhase::kRecover) plan_step(s, ball, walk, next_step);
}

void SoccerTask::plan_dribble_step(const CharacterState& s, const BallState& ball, const GaitStatus& walk) {
  DribbleSituation d;
  d.p_WStance = s.joints[legs_.ankle_of(walk.stance)].anchor_W.head<2>();
  d.swing = walk.swing;
  // The stance foot's own yaw frames the step (the walk's heading may lead it in a turn).
  d.stance_yaw = heading_of(s.bodies[model_.joints[legs_.ankle_of(walk.stance)].child].q_WB);
  d.p_WSwing = s.joints[legs_.ankle_of(walk.swing)].anchor_W.head<2>();
  if (walk.planned_step_time > 0.0) d.step_time = walk.planned_step_time;
  d.p_WBall = ball.p_WBl.head<2>();
  d.v_WBall = ball.v_WBl.head<2>();
  d.w_WBall = ball.w_WBl;
  d.p_WAim = target_W_;
  d.lining_up = dribble_step_kind_ && *dribble_step_kind_ != DribbleStep::Kind::kApproach;
  if (footstep_kick()) d.kick_travel = kick_travel(ball);
  const DribbleStep step = footsteps_.plan(d);
  if (step.kind == DribbleStep::Kind::kApproach && !kicks_.empty() &&
      (!dribble_step_kind_ || *dribble_step_kind_ != DribbleStep::Kind::kApproach))
    ++re_approaches_;  // it went round the ball again
  dribble_step_kind_ = step.kind;
  dribble_step_ = step;
  if (!step.touch) return;
  // A touch is a tap in the report (a kick's strike, the kick): planned toe
  // speed now, contact when it comes.
  KickRecord k;
  k.start_time = s.time;
  k.strength = step.toe_speed;
  k.com_speed = s.v_WCom.head<2>().dot(Eigen::Vector2d(std::cos(step.direction), std::sin(step.direction)));
  k.leg = walk.swing;
  kicks_.push_back(k);
  if (footstep_kick()) phase_ = TaskPhase::kKick;
  else ++taps_;
}

double SoccerTask::kick_travel(const BallState& ball) const {
  if (kick_distance_) return *kick_distance_;
  return (target_W_ - ball.p_WBl.head<2>()).norm() + def_.footstep_kick.goal_extra;
}

void SoccerTask::advance_footstep_kick(const BallState& ball) {
  // After the strike step: recover on the walk's own steps if the ball left
  // the foot, else line up and strike again.
  if (phase_ == TaskPhase::kKick) {
    if (kicked_) {
      phase_ = TaskPhase::kRecover;
      recover_steps_left_ = def_.kick.post_kick_steps;
    } else {
      kicks_.pop_back();  // the foot missed the ball: no kick
      phase_ = TaskPhase::kApproach;
    }
  } else if (phase_ == TaskPhase::kRecover) {
    if (--recover_steps_left_ <= 0) phase_ = TaskPhase::kDone;
  } else if (phase_ == TaskPhase::kDone && may_kick_again() &&
             ball.v_WBl.head<2>().norm() < def_.kick.rekick_ball_speed) {
    kicked_ = false;  // the ball stopped short: go and kick it again
    done_heading_.reset();
    phase_ = TaskPhase::kApproach;
  }
}

void SoccerTask::observe_touch(const CharacterState& s, const BallState& ball, const GaitStatus& walk) {
  if (!dribble_step_ || !dribble_step_->touch || kicks_.empty()) return;
  KickRecord& k = kicks_.back();
  const bool touching = leg_touches_ball(s, walk.swing);
  // A kick's strike is a kick once the ball has left the foot.
  if (footstep_kick() && k.contact_time && !touching) kicked_ = true;
  if (k.contact_time || !touching) return;
  const BodyState& toe = s.bodies[toe_body_[index_of(walk.swing)]];
  k.contact_time = s.time;
  k.foot_speed = toe.v_WB.norm();
  k.contact_p_W = ball.p_WBl;
  k.toe_yaw = heading_of(toe.q_WB);
  k.toe_motion_direction = std::atan2(toe.v_WB.y(), toe.v_WB.x());
}

void SoccerTask::advance_after_step(const BallState& ball, const GaitStatus& walk) {
  if (kick_.active()) {
    kick_.end();
    if (kicked_ && skill_ == SoccerSkill::kDribble) {
      kicked_ = false;  // a tap: follow the ball and tap again
      phase_ = TaskPhase::kDribble;
    } else if (kicked_) {
      phase_ = TaskPhase::kRecover;
      recover_steps_left_ = def_.kick.post_kick_steps;
      done_heading_ = walk.heading_reference;
    } else {
      phase_ = TaskPhase::kApproach;  // the kick missed: try again
    }
  } else if (phase_ == TaskPhase::kRecover) {
    if (--recover_steps_left_ <= 0) phase_ = TaskPhase::kDone;
  } else if (phase_ == TaskPhase::kDone && may_kick_again() &&
             ball.v_WBl.head<2>().norm() < def_.kick.rekick_ball_speed) {
    // The ball stopped short: go and kick it again.
    kicked_ = false;
    done_heading_.reset();
    phase_ = TaskPhase::kApproach;
  }
}

double SoccerTask::next_step_length(const CharacterState& s, const GaitStatus& walk) {
  const KickDef& k = def_.kick;
  const Eigen::Vector2d& g = approach_.line_W;
  const Eigen::Vector2d stance_ankle = s.joints[legs_.ankle_of(walk.stance)].anchor_W.head<2>();
  if (last_stance_ankle_W_) {
    const double length = (stance_ankle - *last_stance_ankle_W_).dot(g);
    if (length > k.step_length_range.x() && length < k.step_length_range.y())
      step_length_ += k.step_length_rate * (length - step_length_);
  }
  last_stance_ankle_W_ = stance_ankle;
  if (last_touchdown_time_ >= 0.0) step_time_ = s.time - last_touchdown_time_;
  last_touchdown_time_ = s.time;
  // The next step's length if the walker keeps its pace: the running mean
  // lags when it speeds up out of a turn and the kick window is missed.
  const double v_along = s.v_WCom.head<2>().dot(g);
  const double paced = v_along > k.paced_step_range.x() && step_time_ > 0.0
                           ? std::clamp(v_along * step_time_, k.paced_step_range.x(), k.paced_step_range.y())
                           : step_length_;
  const double w = k.paced_step_weight;
  return w * paced + (1.0 - w) * step_length_;
}

void SoccerTask::plan_step(const CharacterState& s, const BallState& ball, const GaitStatus& walk, double next_step) {
  const KickDef& k = def_.kick;
  const Eigen::Vector2d& g = approach_.line_W;
  const Eigen::Vector2d n(-g.y(), g.x());
  const Eigen::Vector2d b = ball.p_WBl.head<2>();
  const double ahead = (b - s.joints[legs_.ankle_of(walk.stance)].anchor_W.head<2>()).dot(g);
  const double lateral = (b - s.joints[legs_.ankle_of(walk.swing)].anchor_W.head<2>()).dot(n);
  // Kicks, and the dribble's taps when they are gentle kicks.
  const bool striker = skill_ == SoccerSkill::kKick || (skill_ == SoccerSkill::kDribble && def_.dribble.kick_taps);
  const bool may_strike = striker && !kicked_ && !finished_;
  // "auto" kicks with whichever leg is about to swing.
  const bool kicker_swings = k.leg == KickLeg::kAuto || walk.swing == kick_leg(approach_, s);
  const bool well_aligned = approach_.aligned && std::abs(approach_.cross) < k.max_cross_error &&
                            std::abs(approach_.heading_error) < k.max_heading_error;
  if (may_strike && well_aligned && kicker_swings && ahead >= k.window.x() && ahead <= k.window.y() &&
      std::abs(lateral) <= k.lateral_window && ball.v_WBl.head<2>().norm() < k.max_ball_speed) {
    start_kick(s, ball, walk);
  } else if (may_strike && approach_.aligned && ahead > 0.0 && ahead < k.stride_horizon) {
    stride_scale_ = stride_scale_for(ahead, next_step, walk.swing, s);
  } else if (skill_ == SoccerSkill::kDribble && phase_ == TaskPhase::kDribble && def_.dribble.tap &&
             ahead >= def_.dribble.tap_window.x() && ahead <= def_.dribble.tap_window.y() &&
             std::abs(lateral) <= def_.dribble.tap_lateral_window) {
    tap_this_step_ = true;
    ++taps_;
  }
}

void SoccerTask::start_kick(const CharacterState& s, const BallState& ball, const GaitStatus& walk) {
  const KickDef& kd = def_.kick;
  const Eigen::Vector2d b = ball.p_WBl.head<2>();
  const double v_along = s.v_WCom.head<2>().dot(approach_.line_W);
  const double distance = kick_distance_ ? *kick_distance_ : kd.goal_distance_factor * (target_W_ - b).norm();
  // Close to the goal the dribble's last touch is a shot.
  const bool shot = skill_ == SoccerSkill::kKick || (target_W_ - b).norm() < def_.dribble.finish_distance;
  const double strength = shot ? kick_strength_for_distance(kd, distance, v_along) : def_.dribble.tap_strength;
  kick_.begin(strength);
  if (skill_ == SoccerSkill::kDribble) ++taps_;
  KickRecord k;
  k.start_time = s.time;
  k.strength = strength;
  k.com_speed = v_along;
  k.leg = walk.swing;
  // A centred strike sends the ball a little inward of the foot (measured):
  // the strike point is chosen from where a centred strike would send it.
  const double inward = walk.swing == Side::kRight ? kd.inward_launch_bias : -kd.inward_launch_bias;
  k.strike = choose_strike_point(b, ball_.radius, walk.heading_reference + inward, target_W_, kd.strike_offset_per_rad,
                                 kd.max_strike_offset);
  kicks_.push_back(k);
  phase_ = TaskPhase::kKick;
}

double SoccerTask::stride_scale_for(double ahead, double next_step, Side swing, const CharacterState& s) const {
  // Time the steps so that a foot lands with the ball in the window ahead of
  // it while the kicking leg is the one to swing.
  const KickDef& k = def_.kick;
  const bool any_leg = k.leg == KickLeg::kAuto;
  const Side kicker = any_leg ? swing : kick_leg(approach_, s);
  const double target = 0.5 * (k.window.x() + k.window.y());
  // The foot now swinging lands next; it is the support foot unless it kicks.
  const bool lands_as_support = swing != kicker || any_leg;
  const double to_go = ahead - target;  // from the stance ankle to where the support foot should land
  if (!(to_go > 0.0)) return k.stride_scale_range.x();
  const int min_steps = lands_as_support ? 1 : 2;
  const int parity = any_leg ? 1 : 2;
  const int extra = std::max(0, static_cast<int>(std::lround((to_go / next_step - min_steps) / parity)));
  const double steps = min_steps + parity * extra;
  return std::clamp(to_go / (steps * next_step), k.stride_scale_range.x(), k.stride_scale_range.y());
}

bool SoccerTask::contact_planned(Side leg, const GaitStatus& walk) const {
  if (kick_.active() && !kicks_.empty() && kicks_.back().leg == leg) return true;  // a kick or a tap
  return footstep_plans() && dribble_step_ && dribble_step_->touch && walk.swing == leg;  // a touch
}

void SoccerTask::observe_contact(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                                 const Eigen::Vector2d& left) {
  // Ball contact: kick bookkeeping, the dribble's short gain boost, and the
  // contacts nothing planned (a leg's new contact outside its kick or touch).
  bool touching = false;
  for (Side leg : {Side::kLeft, Side::kRight}) {
    const int i = index_of(leg);
    const bool now = leg_touches_ball(s, leg);
    const bool new_contact = now && !leg_touching_[i] && s.time - leg_last_contact_[i] > kBallContactGap;
    if (new_contact && !contact_planned(leg, walk)) {
      BallContact c;
      c.time = s.time;
      c.leg = leg;
      c.foot_speed = s.bodies[toe_body_[i]].v_WB.norm();
      c.p_WBall = ball.p_WBl;
      unplanned_contacts_.push_back(c);
    }
    if (now) leg_last_contact_[i] = s.time;
    leg_touching_[i] = now;
    touching = touching || now;
  }
  if (touching && !touching_) {
    boost_until_ = s.time + def_.dribble.boost_time;
    touch_boost_until_ = s.time + def_.footstep_dribble.touch_boost_time;
  }
  touching_ = touching;
  if (!kick_.active() || kicks_.empty()) return;
  KickRecord& k = kicks_.back();
  const bool leg_touch = leg_touches_ball(s, k.leg);
  if (leg_touch && !k.contact_time) {
    k.contact_time = s.time;
    const BodyState& toe = s.bodies[toe_body_[index_of(k.leg)]];
    k.foot_speed = toe.v_WB.norm();
    k.contact_p_W = ball.p_WBl;
    k.contact_offset = (toe.p_WB.head<2>() - ball.p_WBl.head<2>()).dot(left);
    k.toe_yaw = heading_of(toe.q_WB);
    k.toe_motion_direction = std::atan2(toe.v_WB.y(), toe.v_WB.x());
  }
  if (kick_.observe_contact(leg_touch)) kicked_ = true;
}

void SoccerTask::update_dribble_phase() {
  if (skill_ != SoccerSkill::kDribble || phase_ == TaskPhase::kDone) return;
  const bool close = approach_.aligned && approach_.distance < def_.dribble.lost_distance;
  // The footstep plan approaches the ball too (it steps round it).
  if (footstep_dribble()) {
    phase_ = TaskPhase::kDribble;
    return;
  }
  if (phase_ == TaskPhase::kApproach && close) phase_ = TaskPhase::kDribble;
  if (phase_ == TaskPhase::kDribble && !close) {
    phase_ = TaskPhase::kApproach;
    ++re_approaches_;
  }
}

WalkCommand SoccerTask::command(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                                const Eigen::Vector2d& left) const {
  WalkCommand c;
  c.ball_step = tap_this_step_ || phase_ == TaskPhase::kKick;
  c.heading = approach_.heading;
  c.speed = approach_.speed;
  c.lateral_speed = approach_.lateral_speed;
  if (footstep_kick() && (phase_ == TaskPhase::kApproach || phase_ == TaskPhase::kKick)) {
    footstep_command(s, walk, &c);
    return c;
  }
  switch (phase_) {
    case TaskPhase::kDone:
    case TaskPhase::kRecover:
      c.heading = done_heading_ ? *done_heading_ : walk.heading_reference;
      c.speed = def_.kick.approach_speed;
      c.lateral_speed = 0.0;
      break;
    case TaskPhase::kKick: {
      c.speed = def_.kick.approach_speed;
      const KickRecord& k = kicks_.back();
      const BodyState& toe = s.bodies[toe_body_[index_of(k.leg)]];
      const double error_y = (ball.p_WBl.head<2>() - toe.p_WB.head<2>()).dot(left) + k.strike.offset;
      const double error_rate_y = (ball.v_WBl.head<2>() - toe.v_WB.head<2>()).dot(left);
      c.swing = kick_.adjust(walk.phase, error_y, error_rate_y);
      break;
    }
    case TaskPhase::kDribble:
      c.speed = def_.dribble.speed;
      if (footstep_dribble()) {
        footstep_command(s, walk, &c);
        break;
      }
      [[fallthrough]];
    case TaskPhase::kApproach:
      if (skill_ == SoccerSkill::kKick && approach_.distance < def_.kick.slow_distance)
        c.speed = std::min(c.speed, def_.kick.approach_speed);
      if (tap_this_step_ || s.time < boost_until_ || stride_scale_ != 1.0) c.swing = walking_swing(s, ball, walk, left);
      break;
  }
  return c;
}

void SoccerTask::footstep_command(const CharacterState& s, const GaitStatus& walk, WalkCommand* c) const {
  c->speed = def_.footstep_dribble.speed;
  c->lateral_speed = 0.0;
  c->heading = walk.heading_reference;
  c->ball_step = false;
  // Before the first plan: the walk's own steps, straight on.
  if (!dribble_step_) return;
  c->heading = dribble_step_->footstep.yaw;
  c->footstep_W = dribble_step_->footstep;
  c->swing_touch = dribble_step_->touch;
  c->ball_step = dribble_step_->touch.has_value();
  if (s.time < touch_boost_until_) c->swing_gain_boost = def_.footstep_dribble.touch_boost_scale;
}

SwingAdjust SoccerTask::walking_swing(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                                      const Eigen::Vector2d& left) const {
  SwingAdjust a;
  a.duration_scale = stride_scale_;
  if (tap_this_step_ && !touching_) {
    // Aim the tapping toe at the ball's centre, across the line only as far as the limit.
    a.duration_scale = def_.dribble.tap_duration_scale;
    const Eigen::Vector2d toe = s.bodies[toe_body_[index_of(walk.swing)]].p_WB.head<2>();
    const StrikePoint strike = choose_strike_point(ball.p_WBl.head<2>(), ball_.radius, walk.heading_reference,
                                                   target_W_, def_.kick.strike_offset_per_rad,
                                                   def_.kick.max_strike_offset);
    const double error_y = (ball.p_WBl.head<2>() - toe).dot(left) + strike.offset;
    a.hip_roll = std::clamp(def_.dribble.tap_aim_gain * error_y, -def_.dribble.tap_aim_limit, def_.dribble.tap_aim_limit);
  }
  if (s.time < boost_until_ && def_.dribble.boost_scale != 1.0) {
    a.hip_gain_scale = GainScale{def_.dribble.boost_scale, def_.dribble.boost_scale};
    a.knee_gain_scale = a.hip_gain_scale;
  }
  return a;
}

}  // namespace soccerbiped
