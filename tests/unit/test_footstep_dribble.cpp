// The dribble planned in footsteps (FootstepDribble): the launch law and its
// inverse, and where each kind of step lands relative to the ball.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/soccer/footstep_dribble.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/soccer/soccer_task.hpp"
#include "state_builder.hpp"

using namespace soccerbiped;

namespace {

FootstepDribbleDef shipped() {
  return load_soccer_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/dribble_footstep.json")
      .footstep_dribble;
}

// Walking along +x at 0.35 m a step: the right foot (stance) at the origin,
// the left one swinging from 0.35 m behind it, 0.2 m to its left.
DribbleSituation walking(const Eigen::Vector2d& ball) {
  DribbleSituation s;
  s.p_WStance = Eigen::Vector2d(0.0, 0.0);
  s.p_WSwing = Eigen::Vector2d(-0.35, 0.2);
  s.swing = Side::kLeft;
  s.stance_yaw = 0.0;
  s.step_time = 0.5;
  s.p_WBall = ball;
  s.p_WAim = Eigen::Vector2d(20.0, 0.2);
  return s;
}

Eigen::Vector2d in_stance_frame(const DribbleSituation& s, const Eigen::Vector2d& p_W) { return p_W - s.p_WStance; }

}  // namespace

TEST_CASE("footstep dribble: the launch law rises with the toe speed and its inverse finds the speed") {
  const FootstepDribbleDef def = shipped();
  REQUIRE(def.enabled);
  const FootstepDribble plan(def, BallParams{});
  // The spike's figure: a toe at 1.2 m/s rolled the ball ~0.68 m.
  CHECK(plan.travel_for_toe_speed(1.2) == Approx(0.68).margin(0.1));
  double last = 0.0;
  for (double v = def.toe_speed_range.x(); v <= def.toe_speed_range.y(); v += 0.1) {
    const double d = plan.travel_for_toe_speed(v);
    CHECK(d > last);
    last = d;
    CHECK(plan.toe_speed_for_travel(d) == Approx(v).margin(1e-6));
  }
  // Out of reach either way: the ends of the range.
  CHECK(plan.toe_speed_for_travel(0.01) == Approx(def.toe_speed_range.x()));
  CHECK(plan.toe_speed_for_travel(100.0) == Approx(def.toe_speed_range.y()));
}

TEST_CASE("footstep dribble: a ball in the swing foot's reach is touched toward the aim, the foot landing behind it") {
  const FootstepDribbleDef def = shipped();
  const FootstepDribble planner(def, BallParams{});
  const DribbleSituation s = walking({0.55, 0.2});
  const DribbleStep step = planner.plan(s);
  REQUIRE(step.kind == DribbleStep::Kind::kTouch);
  REQUIRE(step.touch);
  const Eigen::Vector2d aim_dir = (s.p_WAim - s.p_WBall).normalized();
  // The toe meets the ball's back at its equator, moving along the aim at the planned speed.
  const Eigen::Vector2d contact = s.p_WBall - def.contact_offset * aim_dir;
  CHECK((step.touch->p_W.head<2>() - contact).norm() < 1e-9);
  CHECK(step.touch->p_W.z() == Approx(def.touch_height));
  CHECK(step.touch->v_W.head<2>().norm() == Approx(step.toe_speed));
  CHECK(step.touch->v_W.head<2>().normalized().dot(aim_dir) == Approx(1.0));
  CHECK(step.toe_speed >= def.toe_speed_range.x());
  CHECK(step.toe_speed <= def.toe_speed_range.y());
  // It lands behind the ball, in its lane, a step of the walk's bounds away.
  const Eigen::Vector2d landing = in_stance_frame(s, step.footstep.p_W);
  CHECK(landing.x() < s.p_WBall.x());
  CHECK(landing.x() <= def.max_touch_length);
  CHECK(std::abs(step.footstep.p_W.y() - s.p_WBall.y()) < 0.01);
}

TEST_CASE("footstep dribble: a ball nearer than a stride gets a harder touch only by travel_correction_near") {
  FootstepDribbleDef def = shipped();
  // The ball 0.55 m ahead of the stance foot, in the swing foot's lane: the
  // foot reaches less far than a stride (0.9 of 0.45 m) to touch it.
  const DribbleSituation s = walking({0.55, 0.2});
  const double stride_travel = def.travel_strides * 2.0 * def.stride_share * def.step_length_range.y();
  def.travel_correction_near = 0.0;
  const FootstepDribble plain(def, BallParams{});
  const DribbleStep stride_touch = plain.plan(s);
  REQUIRE(stride_touch.kind == DribbleStep::Kind::kTouch);
  CHECK(stride_touch.toe_speed == Approx(plain.toe_speed_for_travel(stride_travel)).margin(1e-6));
  def.travel_correction_near = 0.5;
  const DribbleStep harder = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(harder.kind == DribbleStep::Kind::kTouch);
  CHECK(harder.toe_speed > stride_touch.toe_speed + 0.01);
}

TEST_CASE("footstep dribble: a ball out of reach is lined up, every step within the walk's bounds") {
  const FootstepDribbleDef def = shipped();
  const FootstepDribble planner(def, BallParams{});
  for (double ahead : {1.2, 2.0, 3.0}) {
    INFO("ball " << ahead << " m ahead");
    const DribbleSituation s = walking({ahead, 0.2});
    const DribbleStep step = planner.plan(s);
    CHECK(step.kind == DribbleStep::Kind::kLineUp);
    CHECK_FALSE(step.touch);
    const Eigen::Vector2d landing = in_stance_frame(s, step.footstep.p_W);
    // The last step was 0.35 m: this one within max_length_change of it, and as wide as allowed.
    CHECK(landing.x() >= 0.35 - def.max_length_change - 1e-9);
    CHECK(landing.x() <= 0.35 + def.max_length_change + 1e-9);
    CHECK(landing.y() >= def.width_range.x() - 1e-9);
    CHECK(landing.y() <= def.width_range.y() + 1e-9);
    CHECK(std::abs(wrap_angle(step.footstep.yaw - s.stance_yaw)) <= def.max_turn + 1e-9);
  }
}

TEST_CASE("footstep dribble: a ball behind the walker is approached, and no landing puts the sole on it") {
  const FootstepDribbleDef def = shipped();
  const FootstepDribble planner(def, BallParams{});
  const BallParams ball;
  for (const Eigen::Vector2d& b : {Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d(0.3, -0.05), Eigen::Vector2d(0.2, 0.3)}) {
    INFO("ball at " << b.transpose());
    const DribbleSituation s = walking(b);
    const DribbleStep step = planner.plan(s);
    CHECK(step.kind != DribbleStep::Kind::kTouch);
    // The sole (heel to toe, half width) keeps the clearance from the ball.
    const Eigen::Vector2d rel = b - step.footstep.p_W;
    const Eigen::Vector2d f(std::cos(step.footstep.yaw), std::sin(step.footstep.yaw));
    const Eigen::Vector2d l(-f.y(), f.x());
    const double reach = ball.radius + def.foot_clearance - 1e-9;
    const bool over_sole = std::abs(rel.dot(l)) < def.foot_half_width + reach && rel.dot(f) > -def.foot_heel - reach &&
                           rel.dot(f) < def.foot_toe + reach;
    CHECK_FALSE(over_sole);
  }
}

TEST_CASE("footstep dribble: far off the way to go, the walker stops before it turns on the spot") {
  const FootstepDribbleDef def = shipped();
  const FootstepDribble planner(def, BallParams{});
  // Ball and goal behind: the way back is 180 degrees off.
  DribbleSituation s = walking({-3.0, 0.0});
  s.p_WAim = Eigen::Vector2d(-20.0, 0.0);
  const DribbleStep walking_on = planner.plan(s);
  CHECK(walking_on.kind == DribbleStep::Kind::kApproach);
  // Still walking 0.35 m steps: slow down first, turning only as much as a walking step may.
  const double half_turn = 0.5 * walking_on.footstep.yaw;  // the step's frame
  const Eigen::Vector2d forward(std::cos(half_turn), std::sin(half_turn));
  CHECK(in_stance_frame(s, walking_on.footstep.p_W).dot(forward) == Approx(0.35 - def.max_length_change));
  CHECK(std::abs(wrap_angle(walking_on.footstep.yaw)) <= def.max_turn + 1e-9);
  // Stopped (the last step 0 m long): a turn on the spot.
  s.p_WSwing = Eigen::Vector2d(0.0, 0.2);
  const DribbleStep turning = planner.plan(s);
  CHECK(std::abs(in_stance_frame(s, turning.footstep.p_W).x()) <= def.spot_length + 1e-9);
  CHECK(std::abs(wrap_angle(turning.footstep.yaw)) == Approx(def.spot_turn));
}

TEST_CASE("footstep dribble: the big turns on the spot come only from standing, and a started turn is finished") {
  const FootstepDribbleDef def = shipped();
  REQUIRE(def.turn_resume < def.turn_in_place);
  const FootstepDribble planner(def, BallParams{});
  // Ball and goal behind, the walker still moving on a short step (0.1 m):
  // the step may be 0 m long, yet a spot turn straight from it is what the
  // footstep walk does not land. It stops turning no more than a walking step.
  DribbleSituation s = walking({-3.0, 0.0});
  s.p_WAim = Eigen::Vector2d(-20.0, 0.0);
  s.p_WSwing = Eigen::Vector2d(-0.1, 0.2);
  const DribbleStep stopping = planner.plan(s);
  CHECK(std::abs(in_stance_frame(s, stopping.footstep.p_W).x()) <= def.spot_length + 1e-9);
  CHECK(std::abs(wrap_angle(stopping.footstep.yaw)) <= def.max_turn + 1e-9);
  // Standing, the way to go off by less than turn_in_place but more than
  // turn_resume: it goes on turning on the spot rather than walking off.
  // (The point behind the ball, 3 m away at `off`, the ball's way along +y.)
  auto standing_toward = [&](double off) {
    DribbleSituation t = walking({0.0, 0.0});
    t.p_WSwing = Eigen::Vector2d(0.0, 0.2);
    const Eigen::Vector2d p_WBehind = Eigen::Vector2d(0.0, 0.1) + 3.0 * Eigen::Vector2d(std::cos(off), std::sin(off));
    t.p_WBall = p_WBehind + Eigen::Vector2d(0.0, def.behind_distance);
    t.p_WAim = t.p_WBall + Eigen::Vector2d(0.0, 20.0);
    return t;
  };
  s = standing_toward(0.5 * (def.turn_resume + def.turn_in_place));
  const DribbleStep turning = planner.plan(s);
  CHECK(turning.kind == DribbleStep::Kind::kApproach);
  CHECK(std::abs(in_stance_frame(s, turning.footstep.p_W).x()) <= def.spot_length + 1e-9);
  CHECK(wrap_angle(turning.footstep.yaw) > def.max_turn);
  // Within turn_resume it walks off.
  s = standing_toward(0.5 * def.turn_resume);
  const DribbleStep walking_off = planner.plan(s);
  CHECK(walking_off.kind == DribbleStep::Kind::kApproach);
  CHECK(in_stance_frame(s, walking_off.footstep.p_W).x() > def.spot_length);
}

TEST_CASE("footstep dribble: the approach picks the side of the ball from between the feet") {
  FootstepDribbleDef def = shipped();
  // The point beside the ball first while less than 0.7 m behind it.
  def.behind_distance = 1.0;
  def.side_pass_switch = 0.3;
  def.side_pass_clearance = 0.0;
  const FootstepDribble planner(def, BallParams{});
  // The ball's way runs along +y through x = 1; the walker stands level
  // with it, facing away (-y), its feet straddling that line: the right foot
  // at x = 0.9, the left at 1.12, so between them it is 1 cm right of the
  // line. Going round, it heads for the same side whichever foot stands
  // (from the stance foot it would flip with every step).
  auto turn_for = [&](Side swing) {
    const Eigen::Vector2d p_WRight(0.9, -0.5), p_WLeft(1.12, -0.5);
    DribbleSituation s;
    s.swing = swing;
    s.p_WStance = swing == Side::kLeft ? p_WRight : p_WLeft;
    s.p_WSwing = swing == Side::kLeft ? p_WLeft : p_WRight;
    s.stance_yaw = -0.5 * M_PI;
    s.step_time = 0.5;
    s.p_WBall = Eigen::Vector2d(1.0, 0.0);
    s.p_WAim = Eigen::Vector2d(1.0, 20.0);
    const DribbleStep step = planner.plan(s);
    REQUIRE(step.kind == DribbleStep::Kind::kApproach);
    return wrap_angle(step.footstep.yaw - s.stance_yaw);
  };
  const double turn_left_swinging = turn_for(Side::kLeft), turn_right_swinging = turn_for(Side::kRight);
  // The right side's point, 0.8 m to +x of behind the ball, is a left turn from facing -y.
  CHECK(turn_left_swinging > 0.0);
  CHECK(turn_right_swinging > 0.0);
}

TEST_CASE("footstep dribble: an approach step changes the width no more than the walk lands") {
  const FootstepDribbleDef def = shipped();
  const FootstepDribble planner(def, BallParams{});
  // The last step landed 0.3 m wide; the ball lies well off to the left, out
  // of line and reach: an approach step, whose lane spacing is step_width,
  // narrows toward it by at most max_width_change.
  DribbleSituation s = walking({3.0, 2.0});
  s.p_WSwing = Eigen::Vector2d(-0.35, 0.3);
  s.p_WAim = Eigen::Vector2d(20.0, 2.0);
  const DribbleStep step = planner.plan(s);
  REQUIRE(step.kind == DribbleStep::Kind::kApproach);
  const double frame = 0.5 * wrap_angle(step.footstep.yaw - s.stance_yaw);
  const Eigen::Vector2d rel = in_stance_frame(s, step.footstep.p_W);
  const double outward = rel.dot(Eigen::Vector2d(-std::sin(frame), std::cos(frame)));  // the left foot swings
  CHECK(outward >= 0.3 - def.max_width_change - 1e-9);
  CHECK(outward <= 0.3 + def.max_width_change + 1e-9);
  REQUIRE(def.step_width < 0.3 - def.max_width_change);  // what it would take unbounded
}

namespace {

// The shipped file with stepping round switched on (round_distance > 0) and
// the line-up cone narrowed to a lane, as measured in experiments.md.
FootstepDribbleDef stepping_round() {
  FootstepDribbleDef def = shipped();
  def.round_distance = 1.0;
  def.round_side_length = 0.0;
  def.round_width_range = {0.12, 0.3};
  def.round_behind = 0.7;
  def.line_tolerance = 0.14;
  def.line_growth = 0.05;
  return def;
}

// Standing facing +x, the feet side by side 0.2 m apart about the origin;
// `swing` is the foot about to swing.
DribbleSituation standing(Side swing, const Eigen::Vector2d& ball, const Eigen::Vector2d& aim) {
  DribbleSituation s;
  const Eigen::Vector2d p_WLeft(0.0, 0.1), p_WRight(0.0, -0.1);
  s.swing = swing;
  s.p_WStance = swing == Side::kLeft ? p_WRight : p_WLeft;
  s.p_WSwing = swing == Side::kLeft ? p_WLeft : p_WRight;
  s.step_time = 0.5;
  s.p_WBall = ball;
  s.p_WAim = aim;
  return s;
}

}  // namespace

TEST_CASE("footstep dribble: stepping round, a walker behind the ball and off its line steps aside facing the aim") {
  const FootstepDribbleDef def = stepping_round();
  const FootstepDribble planner(def, BallParams{});
  // The ball 1 m ahead and 0.6 m to the right, its way along +x: the walker
  // faces the aim already and steps right, toward the ball's line, on the
  // spot: the right foot wide, the left one narrow.
  const Eigen::Vector2d ball(1.0, -0.6), aim(20.0, -0.6);
  const DribbleStep right = planner.plan(standing(Side::kRight, ball, aim));
  const DribbleStep left = planner.plan(standing(Side::kLeft, ball, aim));
  for (const DribbleStep* step : {&right, &left}) {
    CHECK(step->kind == DribbleStep::Kind::kApproach);
    CHECK(wrap_angle(step->footstep.yaw) == Approx(0.0).margin(1e-9));  // no turn
    CHECK(step->footstep.p_W.x() == Approx(0.0).margin(1e-9));         // neither ahead nor back
  }
  // From the left stance foot at y = 0.1 the right one lands the widest
  // way, and from the right one at y = -0.1 the left one the narrowest.
  CHECK(right.footstep.p_W.y() == Approx(0.1 - def.round_width_range.y()));
  CHECK(left.footstep.p_W.y() == Approx(-0.1 + def.round_width_range.x()));
  // Without stepping round (the shipped default) it turns on the spot to
  // face the point behind the ball, to walk there (0.7 m to its right:
  // 0.6 m would be within the line's cone, and it would line up).
  const FootstepDribbleDef walking_def = shipped();
  REQUIRE(walking_def.round_distance == 0.0);
  const Eigen::Vector2d off_cone(0.0, -0.1);
  const DribbleStep turning =
      FootstepDribble(walking_def, BallParams{}).plan(standing(Side::kRight, ball + off_cone, aim + off_cone));
  CHECK(turning.kind == DribbleStep::Kind::kApproach);
  CHECK(wrap_angle(turning.footstep.yaw) == Approx(-walking_def.spot_turn));
}

TEST_CASE("footstep dribble: stepping round from beside the ball, the walker steps back before it steps aside") {
  const FootstepDribbleDef def = stepping_round();
  const FootstepDribble planner(def, BallParams{});
  const BallParams ball_params;
  // The ball beside the right foot, a little ahead: a step aside would put
  // the right foot on it. The walker steps back, its width unchanged, and
  // the sole keeps clear of the ball.
  const Eigen::Vector2d ball(0.2, -0.4), aim(20.0, -0.4);
  for (Side swing : {Side::kLeft, Side::kRight}) {
    INFO((swing == Side::kLeft ? "left" : "right") << " foot swings");
    const DribbleSituation s = standing(swing, ball, aim);
    const DribbleStep step = planner.plan(s);
    CHECK(step.kind == DribbleStep::Kind::kApproach);
    CHECK(step.footstep.p_W.x() == Approx(-def.round_back));
    CHECK(std::abs(step.footstep.p_W.y() - s.p_WStance.y()) == Approx(def.step_width));
    const Eigen::Vector2d rel = ball - step.footstep.p_W;
    const bool over_sole = std::abs(rel.y()) < def.foot_half_width + ball_params.radius &&
                           rel.x() > -def.foot_heel - ball_params.radius && rel.x() < def.foot_toe + ball_params.radius;
    CHECK_FALSE(over_sole);
  }
}

TEST_CASE("footstep dribble: once lining up, the walker keeps at it at the edge of the line's cone") {
  FootstepDribbleDef def = shipped();
  def.line_keep = 1.3;
  const FootstepDribble planner(def, BallParams{});
  // Between the feet the walker is at (-0.175, 0.1); the ball 1.5 m ahead,
  // its way along +x, and the walker 1.1 times the cone's half width off it.
  const double behind = 1.5 + 0.175;
  const double half_width = def.line_tolerance + def.line_growth * behind;
  DribbleSituation s = walking({1.5, 0.1 - 1.1 * half_width});
  s.p_WAim = s.p_WBall + Eigen::Vector2d(20.0, 0.0);
  s.lining_up = false;
  CHECK(planner.plan(s).kind == DribbleStep::Kind::kApproach);
  s.lining_up = true;
  CHECK(planner.plan(s).kind == DribbleStep::Kind::kLineUp);
  // Past line_keep times the half width it goes round again.
  s.p_WBall.y() = 0.1 - 1.05 * def.line_keep * half_width;
  s.p_WAim = s.p_WBall + Eigen::Vector2d(20.0, 0.0);
  CHECK(planner.plan(s).kind == DribbleStep::Kind::kApproach);
}

TEST_CASE("footstep dribble: lining up off the ball's line, the walker turns toward its lane") {
  FootstepDribbleDef def = shipped();
  def.line_steer = 0.5;
  // The ball 2.5 m ahead, its way along +x, 0.7 m right of the walker's middle.
  DribbleSituation s = walking({2.5, -0.6});
  s.p_WAim = s.p_WBall + Eigen::Vector2d(20.0, 0.0);
  const DribbleStep steered = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(steered.kind == DribbleStep::Kind::kLineUp);
  CHECK(steered.footstep.yaw < -0.05);
  CHECK(steered.footstep.yaw >= -def.max_turn - 1e-9);
  // Without steering it faces the aim, along +x.
  def.line_steer = 0.0;
  const DribbleStep facing = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(facing.kind == DribbleStep::Kind::kLineUp);
  CHECK(facing.footstep.yaw == Approx(0.0).margin(1e-9));
}

TEST_CASE("footstep dribble: lining up while it still turns, the walker shortens its step") {
  FootstepDribbleDef def = shipped();
  // On the ball's line 1.5 m behind it, facing 0.3 rad off its way: a
  // full step would carry the walker on past the line before it turned.
  DribbleSituation s = walking({1.3, -0.4});
  s.p_WAim = s.p_WBall + 20.0 * Eigen::Vector2d(std::cos(-0.3), std::sin(-0.3));
  def.line_turn_slow = 0.0;
  const DribbleStep full = FootstepDribble(def, BallParams{}).plan(s);
  def.line_turn_slow = 0.15;
  const DribbleStep slowed = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(full.kind == DribbleStep::Kind::kLineUp);
  REQUIRE(slowed.kind == DribbleStep::Kind::kLineUp);
  const double full_forward = in_stance_frame(s, full.footstep.p_W).x();
  const double slowed_forward = in_stance_frame(s, slowed.footstep.p_W).x();
  CHECK(slowed_forward < full_forward - 0.05);
  // It turns as much, and slows no faster than the walk lands.
  CHECK(slowed.footstep.yaw == Approx(full.footstep.yaw).margin(1e-9));
  CHECK(slowed_forward >= 0.35 - def.max_length_change - 0.01);
}

TEST_CASE("footstep dribble: a ball just touched, sliding with backspin, is lined up nearer with slide_deceleration") {
  FootstepDribbleDef def = shipped();
  // The ball 1.6 m ahead in the left foot's lane, just touched: 1.2 m/s with
  // backspin. Taken as rolling it is predicted 0.4 m farther than it goes.
  DribbleSituation s = walking({1.6, 0.2});
  s.v_WBall = Eigen::Vector2d(1.2, 0.0);
  s.w_WBall = Eigen::Vector3d(0.0, -1.2 / BallParams{}.radius, 0.0);
  def.slide_deceleration = 0.0;
  const DribbleStep rolling = FootstepDribble(def, BallParams{}).plan(s);
  def.slide_deceleration = 3.0;
  const DribbleStep sliding = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(rolling.kind == DribbleStep::Kind::kLineUp);
  REQUIRE(sliding.kind == DribbleStep::Kind::kLineUp);
  const double rolling_forward = in_stance_frame(s, rolling.footstep.p_W).x();
  const double sliding_forward = in_stance_frame(s, sliding.footstep.p_W).x();
  CHECK(sliding_forward < rolling_forward - 0.05);
  CHECK(sliding_forward >= 0.35 - def.max_length_change - 1e-9);
  // A ball that rolls without slip is predicted the same either way.
  s.w_WBall = rolling_angular_velocity(Eigen::Vector3d(1.2, 0.0, 0.0), BallParams{}.radius);
  const DribbleStep rolled = FootstepDribble(def, BallParams{}).plan(s);
  CHECK((rolled.footstep.p_W - rolling.footstep.p_W).norm() < 1e-9);
}

TEST_CASE("footstep dribble: a close ball is touched softer rather than stepped round") {
  FootstepDribbleDef def = shipped();
  // Standing (the feet level), the ball 0.4 m ahead in the left foot's lane:
  // a touch at the wanted speed would land the foot past the first step's
  // start_step; a softer one, which follows through less, lands within it.
  DribbleSituation s = walking({0.4, 0.2});
  s.p_WSwing = Eigen::Vector2d(0.0, 0.2);
  s.p_WAim = s.p_WBall + Eigen::Vector2d(20.0, 0.0);
  def.soften_to_fit = false;
  CHECK(FootstepDribble(def, BallParams{}).plan(s).kind != DribbleStep::Kind::kTouch);
  def.soften_to_fit = true;
  const FootstepDribble planner(def, BallParams{});
  const DribbleStep step = planner.plan(s);
  REQUIRE(step.kind == DribbleStep::Kind::kTouch);
  CHECK(in_stance_frame(s, step.footstep.p_W).x() <= def.start_step + 1e-9);
  CHECK(step.toe_speed >= def.toe_speed_range.x() - 1e-9);
  CHECK(step.toe_speed < planner.toe_speed_for_travel(def.travel_strides * 2.0 * def.step_length_range.y() *
                                                      def.stride_share));
}

namespace {
// Met in a dribble (ODE): walking slowly along +x, the left foot standing at
// the origin after a 0.21 m step 0.15 m wide; the ball 0.43 m ahead, 0.17 m
// to the right, its way turned 0.12 rad left. The right foot's touch lands
// 0.20 m out, half a centimetre wider than the step may change.
DribbleSituation just_too_wide() {
  DribbleSituation s;
  s.p_WStance = Eigen::Vector2d(0.0, 0.0);
  s.p_WSwing = Eigen::Vector2d(-0.21, -0.152);
  s.swing = Side::kRight;
  s.stance_yaw = 0.0;
  s.step_time = 0.45;
  s.p_WBall = Eigen::Vector2d(0.43, -0.17);
  s.p_WAim = s.p_WBall + 20.0 * Eigen::Vector2d(std::cos(0.12), std::sin(0.12));
  s.lining_up = true;
  return s;
}
// How far out to the swing's side a landing is, in the stance frame [m].
double outward_of(const DribbleSituation& s, const DribbleStep& step) {
  return (s.swing == Side::kLeft ? 1.0 : -1.0) * (step.footstep.p_W - s.p_WStance).y();
}
}  // namespace

TEST_CASE("footstep dribble: a touch that lands just beyond the bounds is played, landing within them, with touch_fit") {
  FootstepDribbleDef def = shipped();
  const DribbleSituation s = just_too_wide();
  const double widest = 0.152 + def.max_width_change;
  def.touch_fit = 0.0;
  const DribbleStep refused = FootstepDribble(def, BallParams{}).plan(s);
  CHECK(refused.kind != DribbleStep::Kind::kTouch);
  def.touch_fit = 0.03;
  const DribbleStep step = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(step.kind == DribbleStep::Kind::kTouch);
  REQUIRE(step.touch);
  // The toe still passes the ball's back; the foot lands at the bounds' edge.
  const Eigen::Vector2d aim_dir = (s.p_WAim - s.p_WBall).normalized();
  CHECK((step.touch->p_W.head<2>() - (s.p_WBall - def.contact_offset * aim_dir)).norm() < 1e-9);
  CHECK(outward_of(s, step) <= widest + 1e-9);
  CHECK(outward_of(s, step) >= widest - 0.03);
}

TEST_CASE("footstep dribble: when no landing within the bounds clears the ball, the roomiest one within them is taken") {
  FootstepDribbleDef def = shipped();
  def.touch_fit = 0.0;  // the touch refused: it lines up, the ball in its own lane
  const DribbleSituation s = just_too_wide();
  const double widest = std::min(def.width_range.y(), 0.152 + def.max_width_change);
  def.fallback_within_bounds = false;
  const DribbleStep wide = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(wide.kind == DribbleStep::Kind::kLineUp);
  CHECK(outward_of(s, wide) > widest + 0.1);
  def.fallback_within_bounds = true;
  const DribbleStep kept = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(kept.kind == DribbleStep::Kind::kLineUp);
  CHECK(outward_of(s, kept) <= widest + 1e-9);
  CHECK(outward_of(s, kept) >= def.width_range.x() - 1e-9);
}

TEST_CASE("footstep dribble: standing astride a ball at its toes, the ball foot steps back into its lane") {
  FootstepDribbleDef def = shipped();
  def.line_keep = 1.3;
  // Standing, the feet 0.41 m apart: the left (stance) at y = 0.25, the right
  // at y = -0.16; the ball between them, 0.22 m ahead, its way along +x. No
  // touch reaches it within walking widths of at most 0.3 m (a narrower
  // width_range lets the swing reach the ball's lane), and a step in its lane
  // within the walking lengths would put the sole on it.
  def.width_range = Eigen::Vector2d(0.12, 0.3);
  DribbleSituation s;
  s.p_WStance = Eigen::Vector2d(0.0, 0.25);
  s.p_WSwing = Eigen::Vector2d(0.0, -0.16);
  s.swing = Side::kRight;
  s.stance_yaw = 0.0;
  s.step_time = 0.5;
  s.p_WBall = Eigen::Vector2d(0.22, 0.0);
  s.p_WAim = Eigen::Vector2d(20.22, 0.0);
  s.lining_up = true;
  def.line_back = 0.0;
  const DribbleStep stuck = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(stuck.kind == DribbleStep::Kind::kLineUp);
  CHECK(std::abs(stuck.footstep.p_W.y() - s.p_WBall.y()) > def.foot_half_width);
  def.line_back = 0.25;
  const DribbleStep back = FootstepDribble(def, BallParams{}).plan(s);
  REQUIRE(back.kind == DribbleStep::Kind::kLineUp);
  CHECK(back.footstep.p_W.x() < -0.05);
  CHECK(back.footstep.p_W.x() >= -def.line_back - 1e-9);
  CHECK(std::abs(back.footstep.p_W.y() - s.p_WBall.y()) < 0.03);
}

TEST_CASE("footstep dribble: with side_pass_clearance, a clear way goes straight to behind the ball") {
  FootstepDribbleDef def = shipped();
  // Walking along +y at 0.35 m a step (right foot standing at the origin),
  // the ball's way along +x: the ball at (0.5, 1.2), the point behind it
  // 0.28 rad left of the heading, the point beside it (on the walker's
  // side, toward -y) 0.61 rad, more than turn_in_place.
  DribbleSituation s;
  s.p_WStance = Eigen::Vector2d(0.0, 0.0);
  s.p_WSwing = Eigen::Vector2d(-0.2, -0.35);
  s.swing = Side::kLeft;
  s.stance_yaw = 0.5 * M_PI;
  s.step_time = 0.5;
  s.p_WBall = Eigen::Vector2d(0.5, 1.2);
  s.p_WAim = Eigen::Vector2d(20.5, 1.2);
  def.behind_distance = 1.0;
  def.side_pass = 0.8;
  def.side_pass_switch = 0.3;
  def.turn_in_place = 0.5;
  auto step_length = [&](const FootstepDribbleDef& d) {
    const DribbleStep step = FootstepDribble(d, BallParams{}).plan(s);
    REQUIRE(step.kind == DribbleStep::Kind::kApproach);
    const double frame = 0.5 * (s.stance_yaw + step.footstep.yaw);
    return (step.footstep.p_W - s.p_WStance).dot(Eigen::Vector2d(std::cos(frame), std::sin(frame)));
  };
  // The rule by distance behind (0.6 m, less than behind_distance − side_pass_switch): beside first, so it slows to turn.
  def.side_pass_clearance = 0.0;
  CHECK(step_length(def) == Approx(0.35 - def.max_length_change).margin(1e-6));
  // The straight way to behind passes the ball 0.96 m off: it walks on.
  def.side_pass_clearance = 0.6;
  CHECK(step_length(def) > 0.35);
}

TEST_CASE("footstep dribble: the skill file names every field, and bad values are refused with their path") {
  std::vector<std::string> missing;
  const std::string path = SOCCERBIPED_SOURCE_DATA_DIR "/controllers/dribble_footstep.json";
  load_soccer_controller_file(path);
  parse_soccer_controller(R"({"schema": "soccerbiped.soccer/1", "footstep_dribble": {"enabled": true}})", "mine.json",
                          &missing);
  CHECK(std::find(missing.begin(), missing.end(), "/footstep_dribble/touch_share") != missing.end());
  CHECK_THROWS_WITH(
      parse_soccer_controller(R"({"schema": "soccerbiped.soccer/1", "footstep_dribble": {"touch_share": 2}})", "mine.json"),
      Catch::Contains("mine.json") && Catch::Contains("/footstep_dribble/touch_share"));
  CHECK_THROWS_WITH(parse_soccer_controller(
                        R"({"schema": "soccerbiped.soccer/1", "footstep_dribble": {"toe_speed_range": [1.8, 0.6]}})",
                        "mine.json"),
                    Catch::Contains("/footstep_dribble/toe_speed_range"));
  CHECK_THROWS_WITH(
      parse_soccer_controller(R"({"schema": "soccerbiped.soccer/1", "footstep_dribble": {"turn_resume": -0.1}})", "mine.json"),
      Catch::Contains("/footstep_dribble/turn_resume"));
}

TEST_CASE("footstep dribble: after a foot meets the ball the swing's gains are boosted for touch_boost_time") {
  const CharacterModel& feet = human_feet_character();
  const auto boosts = [&](double scale, double time) {
    SoccerControllerDef def = load_soccer_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/dribble_footstep.json");
    def.footstep_dribble.touch_boost_scale = scale;
    def.footstep_dribble.touch_boost_time = time;
    SoccerTask task(feet, def, SoccerSkill::kDribble, BallParams{}, Eigen::Vector2d(20.0, 0.0));
    BallState ball;
    ball.p_WBl = Eigen::Vector3d(0.6, -0.1, 0.11);
    GaitStatus walk;
    int right_foot = -1;
    for (int b = 0; b < static_cast<int>(feet.bodies.size()) && right_foot < 0; ++b)
      if (feet.bodies[b].foot == FootSide::kRight) right_foot = b;
    REQUIRE(right_foot >= 0);
    // The walk's entry steps go by, then a planned step swings the right foot.
    std::vector<double> boost_at;
    for (int step = 0; step <= def.footstep_dribble.entry_steps; ++step) {
      walk.steps_taken = step;
      task.update(soccerbiped::testing::StateBuilder(feet).time(0.5 * step).build(), ball, walk);
    }
    // The right foot meets the ball at 1.2 s, for 0.05 s.
    for (const double t : {1.1, 1.2, 1.25, 1.3, 1.6, 1.68, 1.75}) {
      CharacterState s = soccerbiped::testing::StateBuilder(feet).time(t).build();
      s.bodies[right_foot].contact.touches_ball = t >= 1.2 && t < 1.3;
      boost_at.push_back(task.update(s, ball, walk).swing_gain_boost);
    }
    return boost_at;
  };
  CHECK(boosts(2.0, 0.5) == std::vector<double>{1.0, 2.0, 2.0, 2.0, 2.0, 2.0, 1.0});
  // The shipped file has it off.
  const FootstepDribbleDef def = shipped();
  CHECK(boosts(def.touch_boost_scale, def.touch_boost_time) == std::vector<double>(7, 1.0));
}
