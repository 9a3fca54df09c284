#include "soccerbiped/soccer/footstep_dribble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/soccer/ball_prediction.hpp"

namespace soccerbiped {
namespace {

Eigen::Vector2d unit(double heading) { return {std::cos(heading), std::sin(heading)}; }
Eigen::Vector2d left_of(double heading) { return {-std::sin(heading), std::cos(heading)}; }
double side_sign(Side swing) { return swing == Side::kLeft ? 1.0 : -1.0; }
// Between the feet, about under the pelvis: where the walker "is" for
// directions. From a stance foot they would swing with every step.
Eigen::Vector2d body_of(const DribbleSituation& s) { return 0.5 * (s.p_WStance + s.p_WSwing); }
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
// The footstep walk lands within ~3 cm: a last step that short was a step on the spot.
constexpr double kLandingTolerance = 0.03;

}  // namespace

double FootstepDribble::travel_for_toe_speed(double v_toe) const {
  const double launch = std::max(0.0, def_.launch_gain * v_toe + def_.launch_offset);
  const double rolling = std::max(0.0, def_.rolling_share * launch + def_.rolling_offset);
  // Sliding with backspin, the ball slows about linearly to its rolling speed.
  const double sliding = 0.5 * (launch + rolling) * def_.slide_time;
  return sliding + rolling_stop_distance(rolling, ball_);
}

double FootstepDribble::toe_speed_for_travel(double travel) const {
  // The law rises with the toe speed: bisect within the range.
  double lo = def_.toe_speed_range.x(), hi = def_.toe_speed_range.y();
  if (travel <= travel_for_toe_speed(lo)) return lo;
  if (travel >= travel_for_toe_speed(hi)) return hi;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (travel_for_toe_speed(mid) < travel ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double FootstepDribble::kick_toe_speed_for_travel(double travel) const {
  const std::vector<Eigen::Vector2d>& law = kick_.travel_by_toe_speed;
  if (travel <= law.front().y()) return law.front().x();
  for (std::size_t i = 1; i < law.size(); ++i) {
    if (travel > law[i].y()) continue;
    const double share = (travel - law[i - 1].y()) / (law[i].y() - law[i - 1].y());
    return law[i - 1].x() + share * (law[i].x() - law[i - 1].x());
  }
  return law.back().x();
}

double FootstepDribble::toe_speed_for(double travel, const DribbleSituation& s) const {
  return s.kick_travel ? kick_toe_speed_for_travel(travel) : toe_speed_for_travel(travel);
}

Eigen::Vector2d FootstepDribble::predict(const DribbleSituation& s, double t) const {
  // A ball whose spin is unknown (zero) while it moves is taken as rolling.
  if (s.w_WBall.isZero() && !s.v_WBall.isZero()) return predict_rolling_ball(s.p_WBall, s.v_WBall, ball_, t);
  return predict_sliding_ball(s.p_WBall, s.v_WBall, s.w_WBall, ball_, def_.slide_deceleration, t);
}

double FootstepDribble::turn_toward(double heading, const DribbleSituation& s) const {
  return std::clamp(wrap_angle(heading - s.stance_yaw), -def_.max_turn, def_.max_turn);
}

FootstepDribble::Bounds FootstepDribble::bounds(const DribbleSituation& s, double max_forward) const {
  // The last step, in the stance foot's frame: the walk cannot stop, speed
  // up or change its width much within one step.
  const Eigen::Vector2d last = s.p_WStance - s.p_WSwing;
  const double length = last.dot(unit(s.stance_yaw));
  const double width = std::abs(last.dot(left_of(s.stance_yaw)));
  Bounds b;
  b.last_length = length;
  const double lo = std::max(def_.step_length_range.x(), length - def_.max_length_change);
  const double hi = std::min(max_forward, std::max(def_.start_step, length + def_.max_length_change));
  b.forward = {std::min(lo, hi), hi};
  const double w_lo = std::max(def_.width_range.x(), width - def_.max_width_change);
  const double w_hi = std::min(def_.width_range.y(), width + def_.max_width_change);
  b.outward = {std::min(w_lo, w_hi), std::max(w_lo, w_hi)};
  return b;
}

bool FootstepDribble::standing(const Bounds& b) const {
  return std::abs(b.last_length) <= def_.spot_length + kLandingTolerance;
}

Eigen::Vector2d FootstepDribble::within(const Eigen::Vector2d& p_WWanted, const DribbleSituation& s, double turn,
                                        const Bounds& b) const {
  const double frame = s.stance_yaw + 0.5 * turn;
  const Eigen::Vector2d rel = p_WWanted - s.p_WStance;
  const double sign = side_sign(s.swing);
  const double forward = std::clamp(rel.dot(unit(frame)), b.forward.x(), b.forward.y());
  const double outward = std::clamp(sign * rel.dot(left_of(frame)), b.outward.x(), b.outward.y());
  return landing_at(s, turn, forward, outward);
}

Eigen::Vector2d FootstepDribble::landing_at(const DribbleSituation& s, double turn, double forward,
                                            double outward) const {
  const double frame = s.stance_yaw + 0.5 * turn;
  return s.p_WStance + forward * unit(frame) + side_sign(s.swing) * outward * left_of(frame);
}

double FootstepDribble::beyond_bounds(const Eigen::Vector2d& p_W, const DribbleSituation& s, double turn,
                                      const Bounds& b) const {
  const double frame = s.stance_yaw + 0.5 * turn;
  const Eigen::Vector2d rel = p_W - s.p_WStance;
  const double forward = rel.dot(unit(frame));
  const double outward = side_sign(s.swing) * rel.dot(left_of(frame));
  const double along = std::max({0.0, b.forward.x() - forward, forward - b.forward.y()});
  const double across = std::max({0.0, b.outward.x() - outward, outward - b.outward.y()});
  return std::max(along, across);
}

bool FootstepDribble::path_hits(const Eigen::Vector2d& p_WLanding, double yaw, const Eigen::Vector2d& p_WBall,
                                const DribbleSituation& s) const {
  return path_margin(p_WLanding, yaw, p_WBall, s) <= 0.0;
}

double FootstepDribble::path_margin(const Eigen::Vector2d& p_WLanding, double yaw, const Eigen::Vector2d& p_WBall,
                                    const DribbleSituation& s) const {
  // The swing ankle runs about straight from where it starts.
  constexpr int kSamples = 10;
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= kSamples; ++i)
    margin = std::min(margin, sole_margin(s.p_WSwing + (p_WLanding - s.p_WSwing) * (static_cast<double>(i) / kSamples),
                                          yaw, p_WBall));
  return margin;
}

Eigen::Vector2d FootstepDribble::walkable(const Eigen::Vector2d& p_WCleared, double yaw, const Eigen::Vector2d& p_WBall,
                                          const DribbleSituation& s, double turn, const Bounds& b) const {
  // Clearing the ball may have moved the landing out of the bounds, and a
  // step the walk does not land is a fall: take the clear landing within
  // the bounds nearest to it, and only when there is none the one outside.
  const Eigen::Vector2d p_WIn = within(p_WCleared, s, turn, b);
  double most = path_margin(p_WIn, yaw, p_WBall, s);
  if (most > 0.0) return p_WIn;
  constexpr int kGrid = 8;
  std::optional<Eigen::Vector2d> best;
  Eigen::Vector2d roomiest = p_WIn;  // the most clearance, should none be clear
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const double forward = b.forward.x() + (b.forward.y() - b.forward.x()) * i / kGrid;
      const double outward = b.outward.x() + (b.outward.y() - b.outward.x()) * j / kGrid;
      const Eigen::Vector2d p = landing_at(s, turn, forward, outward);
      const double margin = path_margin(p, yaw, p_WBall, s);
      if (margin > most) {
        most = margin;
        roomiest = p;
      }
      if (margin <= 0.0) continue;
      if (!best || (p - p_WIn).squaredNorm() < (*best - p_WIn).squaredNorm()) best = p;
    }
  }
  if (best) return *best;
  // Within the bounds the sole may pass nearer than foot_clearance, not over the ball.
  return def_.fallback_within_bounds && most > -def_.foot_clearance ? roomiest : p_WCleared;
}

double FootstepDribble::sole_margin(const Eigen::Vector2d& p_WAnkle, double yaw, const Eigen::Vector2d& p_WBall) const {
  const Eigen::Vector2d rel = p_WBall - p_WAnkle;
  const double along = rel.dot(unit(yaw));
  const double across = std::abs(rel.dot(left_of(yaw)));
  const double reach = ball_.radius + def_.foot_clearance;
  // Outside the grown sole by the most of the three ways out.
  return std::max({across - (def_.foot_half_width + reach), -def_.foot_heel - reach - along,
                   along - (def_.foot_toe + reach)});
}

Eigen::Vector2d FootstepDribble::clear_of_ball(const Eigen::Vector2d& p_WLanding, double yaw,
                                               const Eigen::Vector2d& p_WBall, const DribbleSituation& s,
                                               const Bounds& b) const {
  // The sole, heel to toe along the foot and its half width across, kept
  // clear of the ball by a margin, where it lands and on its way there (the
  // swing ankle runs about straight from where it starts).
  if (!path_hits(p_WLanding, yaw, p_WBall, s)) return p_WLanding;
  // Land short of the ball if the step may be that short...
  const Eigen::Vector2d f = unit(yaw);
  const double reach = ball_.radius + def_.foot_clearance;
  // (in the landing's lane, the toe's reach behind the ball)
  const Eigen::Vector2d rel = p_WBall - p_WLanding;
  const Eigen::Vector2d back = p_WLanding + (rel.dot(f) - def_.foot_toe - reach) * f;
  const bool back_clear = (back - s.p_WStance).dot(unit(s.stance_yaw)) >= b.forward.x() &&
                          (p_WBall - back).dot(f) > 0.0;
  if (back_clear) return back;
  // ...else one lane aside of the ball, away from it.
  const double across = std::abs(rel.dot(left_of(yaw)));
  const double away = rel.dot(left_of(yaw)) > 0.0 ? -1.0 : 1.0;
  return p_WLanding + away * std::max(0.0, def_.foot_half_width + reach - across) * left_of(yaw);
}

void FootstepDribble::touch(const Eigen::Vector2d& p_WBall, double direction, double v_toe, DribbleStep* out) const {
  const Eigen::Vector2d d = unit(direction);
  const Eigen::Vector2d p = p_WBall - def_.contact_offset * d;
  SwingTouch t;
  t.p_W = Eigen::Vector3d(p.x(), p.y(), def_.touch_height);
  t.v_W = Eigen::Vector3d(v_toe * d.x(), v_toe * d.y(), 0.0);
  out->kind = DribbleStep::Kind::kTouch;
  out->touch = t;
  out->toe_speed = v_toe;
  out->direction = direction;
}

double FootstepDribble::lane_steer(const DribbleSituation& s, const Eigen::Vector2d& p_WBall, double aim) const {
  if (def_.line_steer <= 0.0) return 0.0;
  // The walker's middle belongs half a step width beside the ball's line
  // (the ball in a foot's lane), on the side it is already on.
  const Eigen::Vector2d rel = body_of(s) - p_WBall;
  const double cross = rel.dot(left_of(aim));
  const double lane = 0.5 * def_.step_width;
  const double error = std::abs(cross) <= lane ? 0.0 : cross - std::copysign(lane, cross);
  const double ahead = std::max(def_.line_steer, -rel.dot(unit(aim)));
  return std::clamp(std::atan2(-error, ahead), -def_.max_line_steer, def_.max_line_steer);
}

void FootstepDribble::line_up(const DribbleSituation& s, double aim, double behind, DribbleStep* out) const {
  // The ball foot is the one on the ball's side; it plays the ball from its
  // lane, the other foot steps one lane beside. Along the line the steps
  // left to the touch share the way evenly: k of them, odd when the ball
  // foot swings now, even when the other does.
  const Eigen::Vector2d p_WBallNext =
      predict(s, (1.0 + def_.touch_share) * s.step_time);
  const double heading = aim + lane_steer(s, p_WBallNext, aim);
  const double turn = turn_toward(heading, s);
  const double frame = s.stance_yaw + 0.5 * turn;
  const Eigen::Vector2d rel = p_WBallNext - behind * unit(aim) - s.p_WStance;
  const double to_touch = rel.dot(unit(frame));
  const double ball_lane = rel.dot(left_of(frame));
  const double sign = side_sign(s.swing);
  const bool ball_foot_swings = sign * ball_lane > 0.5 * def_.step_width;
  int k = ball_foot_swings ? 3 : 2;
  while (to_touch / k > def_.step_length_range.y()) k += 2;
  const double lateral = ball_foot_swings ? ball_lane : ball_lane + sign * def_.step_width;
  // Still turning, it slows: walking, it turns no tighter than ~2 m, and a
  // near ball off to the side would be passed before it faced the line.
  const double to_turn = std::abs(wrap_angle(heading - s.stance_yaw));
  const double slow =
      def_.line_turn_slow > 0.0 && to_turn > def_.line_turn_slow ? def_.line_turn_slow / to_turn : 1.0;
  Bounds b = bounds(s, def_.step_length_range.y());
  // Standing with the ball at its toes, it steps back and to the ball's lane
  // as from standing it may: within its own bounds, it would step on the spot.
  if (def_.line_back > 0.0 && standing(b)) {
    b.forward.x() = std::min(b.forward.x(), -def_.line_back);
    b.outward = def_.round_width_range;
  }
  out->kind = DribbleStep::Kind::kLineUp;
  out->footstep.yaw = s.stance_yaw + turn;
  const Eigen::Vector2d wanted = s.p_WStance + slow * (to_touch / k) * unit(frame) + lateral * left_of(frame);
  const Eigen::Vector2d p_WCleared = clear_of_ball(within(wanted, s, turn, b), out->footstep.yaw, p_WBallNext, s, b);
  out->footstep.p_W = walkable(p_WCleared, out->footstep.yaw, p_WBallNext, s, turn, b);
}

FootstepDribble::Bounds FootstepDribble::round_bounds(const DribbleSituation& s) const {
  // Stepping round, the step may go back and aside as far as the walk lands
  // from standing; its length still changes by at most max_length_change.
  Bounds b = bounds(s, def_.step_length_range.y());
  b.forward.x() = std::min(b.forward.y(), std::max(-def_.round_back, b.last_length - def_.max_length_change));
  b.outward = def_.round_width_range;
  return b;
}

Eigen::Vector2d FootstepDribble::round_landing(const DribbleSituation& s, const Eigen::Vector2d& p_WGoal, double turn,
                                               bool back_first, const Bounds& b) const {
  // The swing foot steps the way to the point: toward its own side by a
  // wider step, toward the stance side by a narrower one, ahead or back
  // along the foot, but little ahead or back while it steps aside. Behind
  // the ball it steps back before it steps aside (aside first would walk
  // into a ball beside it), ahead of the ball aside first.
  const double frame = s.stance_yaw + 0.5 * turn;
  const Eigen::Vector2d to_goal = p_WGoal - body_of(s);
  const double ahead = to_goal.dot(unit(frame));
  const double aside = side_sign(s.swing) * to_goal.dot(left_of(frame));
  const bool backing = back_first && ahead < -kLandingTolerance;
  const double outward = std::clamp(def_.step_width + (backing ? 0.0 : aside), b.outward.x(), b.outward.y());
  const bool side_step = std::abs(outward - def_.step_width) > kLandingTolerance;
  const double lo = side_step ? std::max(b.forward.x(), -def_.round_side_length) : b.forward.x();
  const double hi = side_step ? std::max(lo, std::min(b.forward.y(), def_.round_side_length)) : b.forward.y();
  return landing_at(s, turn, std::clamp(ahead, lo, hi), outward);
}

void FootstepDribble::approach(const DribbleSituation& s, const Eigen::Vector2d& p_WBall, double aim,
                               DribbleStep* out) const {
  // To a point behind the ball on its line, or, level with the ball or ahead
  // of it, first to one beside it on the walker's side. Far from the point
  // the walker walks straight to it, stopping to turn on the spot when far
  // off the way (the footstep walk turns no tighter than ~2 m while
  // walking); near it, it faces the aim and steps round to it.
  const Eigen::Vector2d rel = body_of(s) - p_WBall;
  const double along = rel.dot(unit(aim)), cross = rel.dot(left_of(aim));
  Eigen::Vector2d p_WGoal = p_WBall - def_.behind_distance * unit(aim);
  const bool blocked = def_.side_pass_clearance > 0.0
                           ? distance_to_segment(p_WBall, body_of(s), p_WGoal) < def_.side_pass_clearance
                           : along > -def_.behind_distance + def_.side_pass_switch;
  if (blocked) p_WGoal += (cross >= 0.0 ? 1.0 : -1.0) * def_.side_pass * left_of(aim);
  const bool round = def_.round_distance > 0.0 && (p_WGoal - body_of(s)).norm() <= def_.round_distance;
  // Stepping round from behind the ball, the way to its line is aside
  // (and back to at least round_behind): no need to go round by the side point.
  // The point puts a foot's lane, not the walker, on the ball's line.
  if (round && along < 0.0)
    p_WGoal = p_WBall + std::min(along, -def_.round_behind) * unit(aim) +
              (cross >= 0.0 ? 0.5 : -0.5) * def_.step_width * left_of(aim);
  const Eigen::Vector2d to_goal = p_WGoal - body_of(s);
  const double distance = to_goal.norm();
  const double face = round || distance <= def_.arrive_distance ? aim : std::atan2(to_goal.y(), to_goal.x());
  const double error = wrap_angle(face - s.stance_yaw);
  const Bounds b = round ? round_bounds(s) : bounds(s, def_.step_length_range.y());
  // Stop to turn, or walk on (slower near the point). A walker already
  // turning on the spot finishes the turn (to within turn_resume): walking
  // off after one spot step would stop it again a step later. Stepping
  // round, the steps are short anyway: it stops only far off the aim.
  const bool stop = std::abs(error) > (standing(b) && !round ? def_.turn_resume : def_.turn_in_place);
  const double wanted_length = stop ? 0.0 : std::min(def_.step_length_range.y(), 0.5 * distance);
  const double length = std::clamp(wanted_length, std::max(0.0, b.forward.x()), b.forward.y());
  // The big turns only from standing: a spot turn straight from a moving step
  // is what the footstep walk does not land (footsteps-manoeuvre-hard).
  const bool on_spot = length <= def_.spot_length && standing(b) && (stop || !round);
  const double max_turn = on_spot ? def_.spot_turn : def_.max_turn;
  const double turn = std::clamp(error, -max_turn, max_turn);
  out->kind = DribbleStep::Kind::kApproach;
  out->footstep.yaw = s.stance_yaw + turn;
  const Eigen::Vector2d p_WLanding =
      round && !stop ? round_landing(s, p_WGoal, turn, along < 0.0, b) : landing_at(s, turn, length, def_.step_width);
  const Eigen::Vector2d p_WCleared = clear_of_ball(p_WLanding, out->footstep.yaw, p_WBall, s, b);
  out->footstep.p_W = walkable(p_WCleared, out->footstep.yaw, p_WBall, s, turn, b);
}

bool FootstepDribble::try_touch(const DribbleSituation& s, const Eigen::Vector2d& p_WBallAtTouch, double off_aim,
                                double travel, double nominal_behind, DribbleStep* out) const {
  const double stride = def_.step_length_range.y() * def_.stride_share;
  const double direction = s.stance_yaw + std::clamp(off_aim, -def_.max_direction, def_.max_direction);
  // A strike's foot lands turned to its direction: the ball leaves along the
  // foot (ODE), and turned at most max_turn it left up to 0.2 rad off the aim.
  const double turn = s.kick_travel ? wrap_angle(direction - s.stance_yaw) : turn_toward(direction, s);
  // A ball that lies farther than a stride gets a softer touch (a nearer one
  // a harder touch by travel_correction_near).
  const double reach = (p_WBallAtTouch - nominal_behind * unit(direction) - s.p_WStance).dot(unit(s.stance_yaw));
  const double beyond = reach - stride;  // how much farther than a stride the foot reaches
  // (A kick is struck for its distance from wherever the foot meets the ball.)
  const double correction = s.kick_travel ? 0.0 : beyond > 0.0 ? def_.travel_correction : def_.travel_correction_near;
  const double v_wanted = toe_speed_for(std::max(0.0, travel - correction * beyond), s);
  Bounds b = bounds(s, s.kick_travel ? kick_.max_length : def_.max_touch_length);
  // A strike may land up to max_length ahead whatever the last step was:
  // the walk recovers from it on steps of its own (from standing, the
  // start_step bound kept the walker stepping on the spot before the ball).
  if (s.kick_travel) b.forward.y() = std::max(b.forward.y(), kick_.max_length);
  const double fit = s.kick_travel ? kick_.touch_fit : def_.touch_fit;
  // Softer touches land the foot farther behind the ball (it follows
  // through less): from standing, where the first step is short. (Walking,
  // a softened touch is a reach for a ball that got ahead, and the toe
  // misses it.)
  constexpr int kSofter = 6;
  // (A softened kick falls short: it is struck at its speed or not at all.)
  const double v_least = def_.soften_to_fit && standing(b) && !s.kick_travel ? def_.toe_speed_range.x() : v_wanted;
  for (int i = 0; i <= kSofter; ++i) {
    const double v_toe = v_wanted + (v_least - v_wanted) * i / kSofter;
    const double behind = def_.landing_offset - def_.landing_follow * v_toe;
    const Eigen::Vector2d p_WLanding = p_WBallAtTouch - behind * unit(direction);
    const double outside = beyond_bounds(p_WLanding, s, turn, b);
    if (outside <= fit) {
      touch(p_WBallAtTouch, direction, v_toe, out);
      if (s.kick_travel && kick_.wind_up_time > 0.0) {
        // Back and up from where the swing starts, along the strike.
        const Eigen::Vector2d p = s.p_WSwing - kick_.wind_up_back * unit(direction);
        out->touch->wind_up_W = Eigen::Vector3d(p.x(), p.y(), kick_.wind_up_height);
        out->touch->wind_up_time = kick_.wind_up_time;
      }
      out->footstep.p_W = outside > 0.0 ? within(p_WLanding, s, turn, b) : p_WLanding;
      out->footstep.yaw = s.stance_yaw + turn;
      return true;
    }
    if (v_least == v_wanted) break;
  }
  return false;
}

DribbleStep FootstepDribble::plan(const DribbleSituation& s) const {
  DribbleStep out;
  const double t_touch = def_.touch_share * s.step_time;
  const Eigen::Vector2d p_WBallAtTouch = predict(s, t_touch);
  const Eigen::Vector2d to_aim = s.p_WAim - p_WBallAtTouch;
  const double aim = std::atan2(to_aim.y(), to_aim.x());
  const double off_aim = wrap_angle(aim - s.stance_yaw);

  // How hard a touch would be: a stride's worth, or past the aim point near it (the shot).
  const double stride = def_.step_length_range.y() * def_.stride_share;
  const double travel = s.kick_travel                         ? *s.kick_travel
                        : to_aim.norm() < def_.shot_distance ? to_aim.norm() + def_.shot_extra
                                                             : def_.travel_strides * 2.0 * stride;
  const double nominal_behind = def_.landing_offset - def_.landing_follow * toe_speed_for(travel, s);

  // 1. This foot reaches the ball: play it toward the aim (as far as the foot
  // can turn; a kick only along the aim, from a stance foot within
  // max_off_aim of it).
  const double max_off_aim =
      s.kick_travel ? std::min(kick_.max_off_aim, def_.max_direction) : def_.max_direction + def_.max_turn;
  if (std::abs(off_aim) <= max_off_aim &&
      try_touch(s, p_WBallAtTouch, off_aim, travel, nominal_behind, &out))
    return out;
  // 2. Behind the ball on its line, facing its way: line a foot up with it.
  // (From between the feet: from the stance foot the walker would be on
  // the line with one foot and off it with the next.)
  const Eigen::Vector2d rel = body_of(s) - p_WBallAtTouch;
  const double along = rel.dot(unit(aim)), cross = rel.dot(left_of(aim));
  const double keep = s.lining_up ? def_.line_keep : 1.0;
  if (along < -def_.line_behind / keep &&
      std::abs(cross) < keep * (def_.line_tolerance + def_.line_growth * -along) &&
      std::abs(off_aim) < keep * def_.facing_tolerance) {
    line_up(s, aim, nominal_behind, &out);
    return out;
  }
  // 3. Otherwise go behind it (to where a rolling ball will be met).
  const Intercept meet = intercept_rolling_ball(s.p_WBall, s.v_WBall, ball_, s.p_WStance, 0.6);
  approach(s, meet.p_W, aim, &out);
  return out;
}

}  // namespace soccerbiped
