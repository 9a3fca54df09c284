// The soccer pieces of the core without an engine: the goal and its judge,
// rolling-ball prediction, the strike point, the kick step's shaping, the
// approach law and the skill files' validation.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "soccerbiped/soccer/aim_window.hpp"
#include "soccerbiped/soccer/ball_approach.hpp"
#include "soccerbiped/soccer/ball_prediction.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/kick_step.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/soccer/strike_aim.hpp"

using namespace soccerbiped;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

// A goal at x = 10 facing a ball at the origin: its mouth spans y in ±width/2.
Goal goal_at_ten(double width = 7.32) {
  GoalDef def;
  def.center_W = Eigen::Vector2d(10.0, 0.0);
  def.width = width;
  return Goal(def, Eigen::Vector2d::Zero());
}

std::string error_of(const std::string& json) {
  try {
    parse_soccer_controller(json, "kick.json");
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a goal faces its release point — posts and bar sit at the mouth's edges") {
  const Goal goal = goal_at_ten();
  CHECK(goal.normal_W().isApprox(Eigen::Vector2d(-1.0, 0.0)));
  CHECK(goal.line_W().isApprox(Eigen::Vector2d(0.0, 1.0)));  // left, seen from the field
  const std::vector<StaticBox> boxes = goal.colliders();
  REQUIRE(boxes.size() == 3);
  // Posts: centred 3.66 + 0.06 m either side, up to the bar's top at 2.44 + 0.12 m.
  CHECK(std::abs(boxes[0].center_W.y()) == Approx(3.72));
  CHECK(std::abs(boxes[1].center_W.y()) == Approx(3.72));
  CHECK(boxes[0].center_W.y() * boxes[1].center_W.y() < 0.0);
  CHECK(boxes[0].center_W.z() + boxes[0].half_extents.z() == Approx(2.56));
  CHECK(boxes[2].center_W.z() == Approx(2.5));  // the bar's underside at 2.44 m
  CHECK(boxes[2].half_extents.y() == Approx(3.66));
}

TEST_CASE("the goal judge scores a crossing between the posts and under the bar only") {
  const Goal goal = goal_at_ten();
  SECTION("in the mouth") {
    GoalJudge judge(goal);
    CHECK_FALSE(judge.update(0.0, Eigen::Vector3d(9.9, 1.0, 0.11)));
    const auto c = judge.update(0.01, Eigen::Vector3d(10.1, 1.2, 0.11));
    REQUIRE(c);
    CHECK(c->scored);
    CHECK(c->along == Approx(1.1));  // halfway along the step's segment
    CHECK(c->p_W.x() == Approx(10.0));
    REQUIRE(judge.goal());
  }
  SECTION("wide of the post") {
    GoalJudge judge(goal);
    judge.update(0.0, Eigen::Vector3d(9.9, -3.8, 0.11));
    const auto c = judge.update(0.01, Eigen::Vector3d(10.1, -3.8, 0.11));
    REQUIRE(c);
    CHECK_FALSE(c->scored);
    CHECK_FALSE(judge.goal());
  }
  SECTION("over the bar") {
    GoalJudge judge(goal);
    judge.update(0.0, Eigen::Vector3d(9.9, 0.0, 2.6));
    const auto c = judge.update(0.01, Eigen::Vector3d(10.1, 0.0, 2.6));
    REQUIRE(c);
    CHECK_FALSE(c->scored);
  }
  SECTION("from behind the goal") {
    GoalJudge judge(goal);
    judge.update(0.0, Eigen::Vector3d(10.1, 0.0, 0.11));
    CHECK_FALSE(judge.update(0.01, Eigen::Vector3d(9.9, 0.0, 0.11)));
  }
}

TEST_CASE("an impossible goal is bad input") {
  GoalDef def;
  def.width = 0.0;
  CHECK_THROWS_WITH(Goal(def, Eigen::Vector2d::Zero()), Contains("goal: width: must be > 0"));
  def.width = 7.32;
  def.center_W = Eigen::Vector2d(std::nan(""), 0.0);
  CHECK_THROWS_WITH(Goal(def, Eigen::Vector2d::Zero()), Contains("must be finite"));
  def.center_W = Eigen::Vector2d(3.0, 4.0);
  CHECK_THROWS_WITH(Goal(def, Eigen::Vector2d(3.0, 4.0)), Contains("cannot face a point at its own centre"));
}

TEST_CASE("a rolling ball decelerates at 0.6 rho g / r and stops where v^2/2a says") {
  BallParams p;
  const double a = rolling_deceleration(p);
  CHECK(a == Approx(0.6 * 0.01 * 9.8 / 0.11));  // 0.5345 m/s²
  const Eigen::Vector2d v(3.0, 4.0);             // 5 m/s
  const double stop = rolling_stop_distance(5.0, p);
  CHECK(stop == Approx(25.0 / (2.0 * a)));
  // Long after it stopped, the prediction stays where it came to rest.
  const Eigen::Vector2d rest = predict_rolling_ball(Eigen::Vector2d::Zero(), v, p, 100.0);
  CHECK(rest.norm() == Approx(stop));
  CHECK(rest.normalized().isApprox(v.normalized()));
  // After 1 s: 5 − a/2 metres.
  CHECK(predict_rolling_ball(Eigen::Vector2d::Zero(), v, p, 1.0).norm() == Approx(5.0 - 0.5 * a));
}

TEST_CASE("a sliding ball: backspin lowers its rolling speed, and it is predicted nearer than taken as rolling") {
  BallParams p;
  const double k = p.inertia_factor, r = p.radius;
  const Eigen::Vector2d v(1.5, 0.0);
  // Rolling without slip along +x: the spin about +y is v/r, and nothing changes.
  const Eigen::Vector3d rolling = rolling_angular_velocity(Eigen::Vector3d(1.5, 0.0, 0.0), r);
  CHECK(rolling_velocity_after_slip(v, rolling, p).isApprox(v));
  CHECK(predict_sliding_ball(Eigen::Vector2d::Zero(), v, rolling, p, 3.0, 0.7)
            .isApprox(predict_rolling_ball(Eigen::Vector2d::Zero(), v, p, 0.7)));
  // No spin: it rolls on at v/(1 + k); backspin of v/r: at (1 − k)/(1 + k) of v.
  CHECK(rolling_velocity_after_slip(v, Eigen::Vector3d::Zero(), p).x() == Approx(1.5 / (1.0 + k)));
  const Eigen::Vector3d backspin = -rolling;
  const Eigen::Vector2d v_roll = rolling_velocity_after_slip(v, backspin, p);
  CHECK(v_roll.x() == Approx(1.5 * (1.0 - k) / (1.0 + k)));
  CHECK(v_roll.y() == Approx(0.0).margin(1e-12));
  // Slid at 3 m/s² for (1.5 − v_roll)/3 s, then rolled: nearer than as rolling, and as the two phases add up.
  const double a_slide = 3.0, t = 0.7;
  const double t_slide = (1.5 - v_roll.x()) / a_slide;
  const Eigen::Vector2d slid = predict_sliding_ball(Eigen::Vector2d::Zero(), v, backspin, p, a_slide, t);
  const Eigen::Vector2d after_slide(0.5 * (1.5 + v_roll.x()) * t_slide, 0.0);
  CHECK(slid.isApprox(predict_rolling_ball(after_slide, v_roll, p, t - t_slide)));
  CHECK(slid.x() < predict_rolling_ball(Eigen::Vector2d::Zero(), v, p, t).x() - 0.3);
  // Within the slide: v·t less half the slide's deceleration·t².
  CHECK(predict_sliding_ball(Eigen::Vector2d::Zero(), v, backspin, p, a_slide, 0.1).x() ==
        Approx(1.5 * 0.1 - 0.5 * a_slide * 0.01));
  // Off (no slide deceleration): taken as rolling.
  CHECK(predict_sliding_ball(Eigen::Vector2d::Zero(), v, backspin, p, 0.0, t)
            .isApprox(predict_rolling_ball(Eigen::Vector2d::Zero(), v, p, t)));
}

TEST_CASE("intercepting a ball: at rest it is where it lies — rolling away it is met farther on") {
  BallParams p;
  const Intercept still = intercept_rolling_ball(Eigen::Vector2d(4.0, 0.0), Eigen::Vector2d::Zero(), p,
                                                 Eigen::Vector2d::Zero(), 1.0);
  CHECK(still.time == Approx(4.0).margin(0.05));
  CHECK(still.p_W.isApprox(Eigen::Vector2d(4.0, 0.0)));
  const Intercept away = intercept_rolling_ball(Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(1.0, 0.0), p,
                                                Eigen::Vector2d::Zero(), 1.0);
  CHECK(away.p_W.x() > 2.5);
  // The walker covers the distance in the time found (to the search's 0.05 s).
  CHECK(away.p_W.norm() <= 1.0 * away.time + 1e-9);
  CHECK(away.p_W.norm() > 1.0 * (away.time - 0.05));
}

TEST_CASE("strike the ball's right side to send it left, within the offset limit") {
  const Eigen::Vector2d ball(0.0, 0.0);
  // Straight: strike the centre, the contact point right behind the ball.
  const StrikePoint straight = choose_strike_point(ball, 0.11, 0.0, Eigen::Vector2d(10.0, 0.0), 0.18, 0.04);
  CHECK(straight.offset == Approx(0.0).margin(1e-12));
  CHECK(straight.p_W.isApprox(Eigen::Vector2d(-0.11, 0.0)));
  // Target 0.1 rad to the left of the foot's path: strike 1.8 cm right of centre.
  const StrikePoint left =
      choose_strike_point(ball, 0.11, 0.0, Eigen::Vector2d(10.0 * std::cos(0.1), 10.0 * std::sin(0.1)), 0.18, 0.04);
  CHECK(left.offset == Approx(-0.018));
  CHECK(left.p_W.y() < 0.0);
  // Far off: the limit.
  CHECK(choose_strike_point(ball, 0.11, 0.0, Eigen::Vector2d(0.0, -10.0), 0.18, 0.04).offset == Approx(0.04));
}

TEST_CASE("kick strength follows the distance table, held at its ends") {
  KickDef def;
  def.strength_by_distance = {{5.0, 0.5}, {11.0, 1.0}, {20.0, 1.2}};
  def.reference_speed = 1.0;
  def.distance_speed_gain = 0.0;
  CHECK(kick_strength_for_distance(def, 2.0, 0.8) == Approx(0.5));
  CHECK(kick_strength_for_distance(def, 8.0, 0.8) == Approx(0.75));
  CHECK(kick_strength_for_distance(def, 15.5, 1.2) == Approx(1.1));
  CHECK(kick_strength_for_distance(def, 30.0, 1.0) == Approx(1.2));
}

TEST_CASE("a walker coming in faster kicks with less strength for the same distance") {
  KickDef def;
  def.strength_by_distance = {{5.0, 0.5}, {11.0, 1.0}, {20.0, 1.2}};
  def.reference_speed = 1.0;
  def.distance_speed_gain = 1.5;
  // At the reference speed the table holds as it is.
  CHECK(kick_strength_for_distance(def, 8.0, 1.0) == Approx(0.75));
  // 0.2 m/s faster: looked up at 8·e^(−0.3) = 5.927 m → 0.5 + 0.5·0.927/6.
  CHECK(kick_strength_for_distance(def, 8.0, 1.2) == Approx(0.5 + 0.5 * (8.0 * std::exp(-0.3) - 5.0) / 6.0));
  // Slower: more strength.
  CHECK(kick_strength_for_distance(def, 8.0, 0.8) > 0.75);
}

TEST_CASE("the kick step flexes hip and knee, snaps the knee, aims, then holds the follow-through") {
  KickDef def;
  def.aim_gain = 4.0;
  def.aim_lead = 0.0;
  KickStep kick(def);
  kick.begin(1.0);
  const SwingAdjust at_hip_peak = kick.adjust(def.hip_bump_phase, 0.0);
  CHECK(at_hip_peak.hip_pitch == Approx(def.hip_bump));
  CHECK(at_hip_peak.wait_for_touchdown);
  CHECK(at_hip_peak.torso_without_load);
  CHECK(at_hip_peak.duration_scale == Approx(def.duration_scale));
  const SwingAdjust early = kick.adjust(def.knee_bump_phase, 0.0);
  CHECK(early.knee == Approx(def.knee_bump));
  CHECK_FALSE(early.knee_max);  // before the snap
  REQUIRE(at_hip_peak.knee_max);
  CHECK(*at_hip_peak.knee_max == Approx(def.knee_snap_max));
  // Aim: 4 rad/m of lateral error, limited.
  CHECK(kick.adjust(0.3, 0.02).hip_roll == Approx(0.08));
  CHECK(kick.adjust(0.3, -1.0).hip_roll == Approx(-def.aim_limit));
  // With a look-ahead the aim acts on where the error is going: closing at
  // 0.5 m/s with 0.035 s lead, 2 cm of error is aimed as 2.25 cm, and a toe
  // sweeping across the ball is braked before it gets there.
  KickDef lead_def = def;
  lead_def.aim_lead = 0.035;
  KickStep lead(lead_def);
  lead.begin(1.0);
  CHECK(lead.adjust(0.3, 0.02, 0.5).hip_roll == Approx(4.0 * (0.02 + 0.035 * 0.5)));
  CHECK(lead.adjust(0.3, 0.01, -1.0).hip_roll < 0.0);
  CHECK(kick.adjust(0.3, 0.01, -1.0).hip_roll == Approx(0.04));  // no lead: the rate is ignored
  // Half strength halves the bumps.
  kick.begin(0.5);
  CHECK(kick.adjust(def.hip_bump_phase, 0.0).hip_pitch == Approx(0.5 * def.hip_bump));
  // Contact, then release: the follow-through holds walking targets with the boosted gains.
  CHECK_FALSE(kick.observe_contact(false));
  CHECK_FALSE(kick.observe_contact(true));
  CHECK(kick.stage() == KickStep::Stage::kContact);
  CHECK(kick.observe_contact(false));
  const SwingAdjust follow = kick.adjust(0.8, 0.05);
  CHECK(follow.hip_pitch == 0.0);
  CHECK(follow.hip_roll == 0.0);
  REQUIRE(follow.hip_gain_scale);
  CHECK(follow.hip_gain_scale->kp == Approx(def.post_hip_gain_scale.kp));
  REQUIRE(follow.knee_gain_scale);
  CHECK(follow.knee_gain_scale->kd == Approx(def.post_knee_gain_scale.kd));
}

TEST_CASE("the approach: behind the ball on its line, walk on — off it, side-step back — ahead, go round") {
  ApproachDef def;
  const BallApproach approach(def, BallParams{});
  const Eigen::Vector2d ball(3.0, 0.0), target(14.0, 0.0), still(0.0, 0.0);
  const ApproachOutput on = approach.update(Eigen::Vector2d(1.0, 0.0), still, 0.0, ball, still, target, 0.0);
  CHECK(on.on_line);
  CHECK(on.aligned);
  CHECK(on.along == Approx(-2.0));
  CHECK(on.heading == Approx(0.0).margin(1e-12));
  CHECK(on.lateral_speed == Approx(0.0).margin(1e-12));
  CHECK(on.speed == Approx(def.speed));
  // 10 cm left of the lane: step right (and turn a little right).
  const ApproachOutput left = approach.update(Eigen::Vector2d(1.0, 0.1), still, 0.0, ball, still, target, 0.0);
  CHECK(left.on_line);
  CHECK(left.cross == Approx(0.1));
  CHECK(left.lateral_speed < 0.0);
  CHECK(left.heading < 0.0);
  // The lane offset moves the lane, not the walker: then it is on the lane.
  const ApproachOutput lane = approach.update(Eigen::Vector2d(1.0, 0.1), still, 0.0, ball, still, target, 0.1);
  CHECK(lane.cross == Approx(0.0).margin(1e-12));
  // Ahead of the ball, facing the goal: not aligned; it heads back past the ball's side.
  const ApproachOutput ahead = approach.update(Eigen::Vector2d(4.0, 0.2), still, 0.0, ball, still, target, 0.0);
  CHECK_FALSE(ahead.aligned);
  CHECK(std::abs(ahead.heading) > 1.5);
}

TEST_CASE("a ball rolling past the target is followed where it is, not met beyond the target") {
  ApproachDef def;
  const BallApproach approach(def, BallParams{});
  const Eigen::Vector2d walker(0.0, 0.0), still(0.0, 0.0), target(4.0, 0.0);
  // Rolling at 3 m/s toward a target 2 m on: the intercept would lie past it.
  const Eigen::Vector2d ball(2.0, 0.0), v_ball(3.0, 0.0);
  REQUIRE(intercept_rolling_ball(ball, v_ball, BallParams{}, walker, def.intercept_speed).p_W.x() > target.x());
  const ApproachOutput out = approach.update(walker, still, 0.0, ball, v_ball, target, 0.0);
  CHECK(out.aim_ball_W.isApprox(ball));
  CHECK(out.line_W.isApprox(Eigen::Vector2d::UnitX()));
  CHECK(out.along == Approx(-2.0));
  CHECK(out.aligned);
  // Asked to (a kick's follow-through), it keeps the prediction.
  const ApproachOutput raw = approach.update(walker, still, 0.0, ball, v_ball, target, 0.0, true, false);
  CHECK(raw.aim_ball_W.x() > target.x());
  // Short of the target the prediction still leads the ball.
  const ApproachOutput slow = approach.update(walker, still, 0.0, ball, Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(20.0, 0.0), 0.0);
  CHECK(slow.aim_ball_W.x() > ball.x());
}

TEST_CASE("the approach slows down to turn: full speed facing its way, turn speed facing away") {
  ApproachDef def;
  def.turn_slow = {0.5, 1.2};
  def.turn_speed = 0.3;
  const BallApproach approach(def, BallParams{});
  const Eigen::Vector2d ball(3.0, 0.0), target(14.0, 0.0), still(0.0, 0.0);
  const Eigen::Vector2d walker(1.0, 0.0);
  const double facing = approach.update(walker, still, 0.0, ball, still, target, 0.0).speed;
  const double askew = approach.update(walker, still, 0.85, ball, still, target, 0.0).speed;
  const double away = approach.update(walker, still, 1.5, ball, still, target, 0.0).speed;
  CHECK(facing == Approx(def.speed));
  CHECK(away == Approx(def.turn_speed));
  // Half-way through the band: half-way between the speeds.
  CHECK(askew == Approx(0.5 * (def.speed + def.turn_speed)).margin(0.02));
}

TEST_CASE("skill files: the built-in ones load — bad values name file, path and reason") {
  const SoccerControllerDef kick = default_kick_controller();
  CHECK(kick.name == "kick");
  CHECK(kick.kick.attempts >= 1);
  CHECK(default_dribble_controller().dribble.kick_taps);
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "kick": {"leg": "middle"}})"),
             Equals("kick.json: /kick/leg: expected \"left\", \"right\" or \"auto\", got \"middle\""));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "kick": {"window": [0.5, 0.1]}})"),
             Equals("kick.json: /kick/window: lower 0.5 >= upper 0.1"));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "approach": {"speed": -1}})"),
             Contains("kick.json: /approach/speed: "));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.walk/1"})"), Contains("kick.json: /schema: expected"));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1",
                          "kick": {"strength_by_distance": [[10, 1.0], [5, 0.5]]}})"),
             Equals("kick.json: /kick/strength_by_distance/1: distances must increase"));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "approach": {"turn_slow": [1.2, 0.5]}})"),
             Equals("kick.json: /approach/turn_slow: lower 1.2 >= upper 0.5"));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "kick": {"aim_lead": -0.1}})"),
             Contains("kick.json: /kick/aim_lead: "));
  CHECK(kick.kick.aim_lead > 0.0);
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "dribble": {"tap_strenght": 0.3}})"),
             Catch::Matchers::StartsWith("kick.json: /dribble/tap_strenght: unknown field 'tap_strenght'"));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "pass": {}})"),
             Catch::Matchers::StartsWith("kick.json: /pass: unknown field 'pass'"));
  CHECK(kick.kick.inward_launch_bias > 0.0);
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "kick": {"distance_speed_gain": -1.5}})"),
             Contains("kick.json: /kick/distance_speed_gain: "));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "kick": {"reference_speed": 0}})"),
             Contains("kick.json: /kick/reference_speed: "));
  CHECK(kick.kick.distance_speed_gain > 0.0);
  CHECK(default_dribble_controller().dribble.aim_in_mouth);
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "dribble": {"aim_margin": -0.5}})"),
             Contains("kick.json: /dribble/aim_margin: "));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "dribble": {"aim_in_mouth": 1}})"),
             Contains("kick.json: /dribble/aim_in_mouth: "));
  CHECK_THAT(error_of(R"({"schema": "soccerbiped.soccer/1", "dribble": {"finish_distance": -2}})"),
             Contains("kick.json: /dribble/finish_distance: "));
}

TEST_CASE("aim in the mouth: along the walker's line through the ball, clear of the posts") {
  // Goal line x = 20, mouth from y = -3.66 to 3.66.
  const AimWindow mouth{Eigen::Vector2d(20, 0), Eigen::Vector2d(0, 1), 3.66, 0.5, 0.1};
  // Straight behind the ball, aimed off-centre: the ray meets the line at y = 1.
  const Eigen::Vector2d hit = aim_point(mouth, Eigen::Vector2d(0, 0.5), Eigen::Vector2d(10, 0.75));
  CHECK(hit.x() == Approx(20.0));
  CHECK(hit.y() == Approx(1.0));
  // A ray toward a post is held 0.5 m + 0.1 per metre (10 m here) inside it.
  const Eigen::Vector2d clamped = aim_point(mouth, Eigen::Vector2d(0, -4), Eigen::Vector2d(10, 0));
  CHECK(clamped.y() == Approx(3.66 - 0.5 - 1.0));
  // Close to the line the margin is small: almost the whole mouth is open.
  CHECK(aim_point(mouth, Eigen::Vector2d(18, 0), Eigen::Vector2d(19.5, 3)).y() == Approx(3.66 - 0.5 - 0.05));
  // Ahead of the ball (the ray runs away from the line): the point nearest the ball.
  CHECK(aim_point(mouth, Eigen::Vector2d(12, 1.5), Eigen::Vector2d(10, 1.5)).y() == Approx(1.5));
  CHECK(aim_point(mouth, Eigen::Vector2d(12, 5), Eigen::Vector2d(10, 5)).y() == Approx(3.66 - 0.5 - 1.0));
  // Walking along the goal line: parallel, the nearest point again.
  CHECK(aim_point(mouth, Eigen::Vector2d(10, -1), Eigen::Vector2d(10, 0.2)).y() == Approx(0.2));
  // So far out that the margins close the mouth: its centre.
  CHECK(aim_point(mouth, Eigen::Vector2d(-40, 1), Eigen::Vector2d(-30, 1)).y() == Approx(0.0));
}

TEST_CASE("one source of defaults: the shipped skill files name every field, and the defaults are theirs") {
  std::vector<std::string> missing;
  const SoccerControllerDef kick = parse_soccer_controller(default_kick_controller_json(), "kick.json", &missing);
  CHECK(missing.empty());
  const SoccerControllerDef dribble = parse_soccer_controller(default_dribble_controller_json(), "dribble.json", &missing);
  CHECK(missing.empty());
  // A field left out of a file of one's own is the shipped one's: approach
  // and kick as in kick.json, dribble as in dribble.json.
  SoccerControllerDef defaults;
  defaults.name = "kick";
  SoccerControllerDef expected = kick;
  expected.dribble = dribble.dribble;
  CHECK(soccer_controller_to_json(defaults) == soccer_controller_to_json(expected));
  // The check can fail: one changed default shows.
  defaults.kick.aim_gain = 4.0;
  CHECK(soccer_controller_to_json(defaults) != soccer_controller_to_json(expected));
  // And a file that leaves a field out is told which.
  parse_soccer_controller(R"({"schema": "soccerbiped.soccer/1", "kick": {"aim_gain": 6}})", "mine.json", &missing);
  CHECK(std::find(missing.begin(), missing.end(), "/kick/aim_lead") != missing.end());
  CHECK(std::find(missing.begin(), missing.end(), "/kick/aim_gain") == missing.end());
}

TEST_CASE("a skill written out and read back is the same skill") {
  const SoccerControllerDef dribble = default_dribble_controller();
  const std::string text = soccer_controller_to_json(dribble);
  std::vector<std::string> missing;
  const SoccerControllerDef again = parse_soccer_controller(text, "again.json", &missing);
  CHECK(missing.empty());
  CHECK(soccer_controller_to_json(again) == text);
  CHECK(again.kick.leg == KickLeg::kAuto);
  CHECK(again.kick.strength_by_distance.size() == dribble.kick.strength_by_distance.size());
}
