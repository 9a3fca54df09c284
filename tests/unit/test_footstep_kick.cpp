// The kick on placed feet (FootstepKickDef, planned by FootstepDribble): the
// measured law and its inverse, the strike step the planner gives, the skill
// file, and the kick's bookkeeping in SoccerTask.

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

const std::string kSkill = SOCCERBIPED_SOURCE_DATA_DIR "/controllers/kick_footstep.json";

SoccerControllerDef shipped() { return load_soccer_controller_file(kSkill); }

// Walking along +x: the right foot (stance) at the origin, the left one
// swinging from 0.35 m behind it, 0.2 m to its left; the ball in the left
// foot's lane 0.2 m ahead of the stance foot; a kick of `travel` toward `aim`.
DribbleSituation before_strike(const Eigen::Vector2d& aim, double travel) {
  DribbleSituation s;
  s.p_WStance = Eigen::Vector2d(0.0, 0.0);
  s.p_WSwing = Eigen::Vector2d(-0.35, 0.2);
  s.swing = Side::kLeft;
  s.stance_yaw = 0.0;
  s.step_time = 0.5;
  s.p_WBall = Eigen::Vector2d(0.2, 0.2);
  s.p_WAim = aim;
  s.lining_up = true;
  s.kick_travel = travel;
  return s;
}

}  // namespace

TEST_CASE("footstep kick: the law is linear between its points, and its speeds bound the strike") {
  FootstepKickDef kick;
  kick.travel_by_toe_speed = {{2.0, 2.0}, {3.0, 6.0}, {4.0, 8.0}};
  const FootstepDribble plan(FootstepDribbleDef{}, kick, BallParams{});
  CHECK(plan.kick_toe_speed_for_travel(4.0) == Approx(2.5));
  CHECK(plan.kick_toe_speed_for_travel(7.0) == Approx(3.5));
  CHECK(plan.kick_toe_speed_for_travel(6.0) == Approx(3.0));
  // Nearer or farther than the law goes: its slowest and fastest strikes.
  CHECK(plan.kick_toe_speed_for_travel(0.5) == Approx(2.0));
  CHECK(plan.kick_toe_speed_for_travel(30.0) == Approx(4.0));
}

TEST_CASE("footstep kick: a ball in reach is struck along the aim from a wind-up, at the law's toe speed") {
  const SoccerControllerDef def = shipped();
  REQUIRE(def.footstep_kick.enabled);
  const FootstepDribble planner(def.footstep_dribble, def.footstep_kick, BallParams{});
  // The aim 0.25 rad left of the stance foot: more than a walking step turns (max_turn).
  const double aim_yaw = 0.25;
  REQUIRE(aim_yaw > def.footstep_dribble.max_turn);
  const Eigen::Vector2d ball(0.2, 0.2);
  const DribbleSituation s = before_strike(ball + 10.0 * Eigen::Vector2d(std::cos(aim_yaw), std::sin(aim_yaw)), 5.0);
  const DribbleStep step = planner.plan(s);
  REQUIRE(step.kind == DribbleStep::Kind::kTouch);
  REQUIRE(step.touch);
  CHECK(step.toe_speed == Approx(planner.kick_toe_speed_for_travel(5.0)));
  CHECK(step.direction == Approx(aim_yaw));
  CHECK(step.touch->v_W.head<2>().norm() == Approx(step.toe_speed));
  CHECK(std::atan2(step.touch->v_W.y(), step.touch->v_W.x()) == Approx(aim_yaw));
  // The striking foot lands turned to the aim (the ball leaves along the foot).
  CHECK(step.footstep.yaw == Approx(aim_yaw));
  // The wind-up: behind where the swing starts along the strike, lifted, reached first.
  REQUIRE(step.touch->wind_up_W);
  const Eigen::Vector2d back =
      s.p_WSwing - def.footstep_kick.wind_up_back * Eigen::Vector2d(std::cos(aim_yaw), std::sin(aim_yaw));
  CHECK((step.touch->wind_up_W->head<2>() - back).norm() < 1e-9);
  CHECK(step.touch->wind_up_W->z() == Approx(def.footstep_kick.wind_up_height));
  CHECK(step.touch->wind_up_time == Approx(def.footstep_kick.wind_up_time));
  // A dribble's touch (of a ball a stride ahead) has no wind-up and is far softer.
  DribbleSituation dribble = s;
  dribble.kick_travel.reset();
  dribble.p_WBall = Eigen::Vector2d(0.55, 0.2);
  dribble.p_WAim = Eigen::Vector2d(20.0, 0.2);
  dribble.lining_up = false;
  const DribbleStep touch = planner.plan(dribble);
  REQUIRE(touch.touch);
  CHECK_FALSE(touch.touch->wind_up_W);
  CHECK(touch.toe_speed < step.toe_speed - 1.0);
}

TEST_CASE("footstep kick: it strikes only from a stance foot within max_off_aim of the aim") {
  SoccerControllerDef def = shipped();
  def.footstep_kick.max_off_aim = 0.2;
  const FootstepDribble planner(def.footstep_dribble, def.footstep_kick, BallParams{});
  const Eigen::Vector2d ball(0.2, 0.2);
  const auto aimed = [&](double yaw) {
    return planner.plan(before_strike(ball + 10.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)), 5.0));
  };
  CHECK(aimed(0.15).kind == DribbleStep::Kind::kTouch);
  const DribbleStep off = aimed(0.3);
  CHECK(off.kind != DribbleStep::Kind::kTouch);
  CHECK_FALSE(off.touch);
}

TEST_CASE("footstep kick: the skill file names every field, and a bad law is refused with its path") {
  std::vector<std::string> missing;
  parse_soccer_controller(R"({"schema": "soccerbiped.soccer/1", "footstep_kick": {"enabled": true}})", "mine.json",
                          &missing);
  for (const char* field : {"/footstep_kick/travel_by_toe_speed", "/footstep_kick/wind_up_time",
                            "/footstep_kick/max_off_aim", "/footstep_kick/goal_extra"})
    CHECK(std::find(missing.begin(), missing.end(), field) != missing.end());
  const auto law = [](const std::string& table) {
    return parse_soccer_controller(
        R"({"schema": "soccerbiped.soccer/1", "footstep_kick": {"travel_by_toe_speed": )" + table + "}}", "mine.json");
  };
  CHECK_THROWS_WITH(law("[[2.0, 3.0], [3.0, 2.5]]"),
                    Catch::Contains("mine.json") && Catch::Contains("/footstep_kick/travel_by_toe_speed/1") &&
                        Catch::Contains("both increase"));
  CHECK_THROWS_WITH(law("[[2.0, 3.0]]"), Catch::Contains("at least two"));
  CHECK_THROWS_WITH(law("[[-1.0, 3.0], [2.0, 4.0]]"), Catch::Contains("/footstep_kick/travel_by_toe_speed/0/0"));
  CHECK_THROWS_WITH(parse_soccer_controller(
                        R"({"schema": "soccerbiped.soccer/1", "footstep_kick": {"wind_up_time": -0.1}})", "mine.json"),
                    Catch::Contains("/footstep_kick/wind_up_time"));
}

TEST_CASE("footstep kick: the strike is the kick once the ball leaves the foot, and a miss is not a kick") {
  const CharacterModel& feet = human_feet_character();
  int left_foot = -1;
  for (int b = 0; b < static_cast<int>(feet.bodies.size()) && left_foot < 0; ++b)
    if (feet.bodies[b].foot == FootSide::kLeft) left_foot = b;
  REQUIRE(left_foot >= 0);
  const SoccerControllerDef def = shipped();
  // The ball just ahead of the stance foot in the left foot's lane, the
  // target far along +x: the first planned step strikes it.
  const auto run = [&](bool contact) {
    SoccerTask task(feet, def, SoccerSkill::kKick, BallParams{}, Eigen::Vector2d(20.0, 0.1), 8.0);
    BallState ball;
    ball.p_WBl = Eigen::Vector3d(0.12, 0.1, 0.11);
    GaitStatus walk;
    walk.swing = Side::kLeft;
    walk.stance = Side::kRight;
    for (int step = 0; step <= def.footstep_dribble.entry_steps; ++step) {
      walk.steps_taken = step;
      task.update(soccerbiped::testing::StateBuilder(feet).time(0.5 * step).build(), ball, walk);
    }
    REQUIRE(task.phase() == TaskPhase::kKick);
    REQUIRE(task.kicks().size() == 1);
    CHECK(task.kicks().back().strength == Approx(FootstepDribble(def.footstep_dribble, def.footstep_kick, BallParams{})
                                                     .kick_toe_speed_for_travel(8.0)));
    for (const double t : {1.2, 1.25, 1.3}) {
      CharacterState s = soccerbiped::testing::StateBuilder(feet).time(t).build();
      s.bodies[left_foot].contact.touches_ball = contact && t < 1.3;
      task.update(s, ball, walk);
    }
    // The strike step ends.
    walk.steps_taken += 1;
    std::swap(walk.swing, walk.stance);
    task.update(soccerbiped::testing::StateBuilder(feet).time(1.5).build(), ball, walk);
    return std::make_pair(task.phase(), task.kicks().size());
  };
  const auto [after_kick, kicks] = run(true);
  CHECK(after_kick == TaskPhase::kRecover);
  CHECK(kicks == 1);
  const auto [after_miss, none] = run(false);
  CHECK(after_miss != TaskPhase::kRecover);
  CHECK(none == 0);
}
