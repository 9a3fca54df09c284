// Scenario tests of the footstep walk (CapturePointBalance on the human-feet
// character): footstep plans, speeds, swing touches, on every backend.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>

#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/fall_detector.hpp"
#include "soccerbiped/sim/report.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "footstep_misses.hpp"
#include "test_backends.hpp"

using namespace soccerbiped;
using soccerbiped::testing::backend_names;
using soccerbiped::testing::backends;
using soccerbiped::testing::footstep_misses;
using soccerbiped::testing::largest;
using soccerbiped::testing::median;

namespace {

Scenario footstep_walk(const std::string& backend, double duration) {
  Scenario s;
  s.backend = backend;
  s.duration = duration;
  s.character = human_feet_character();
  s.controller = capture_point_walk_controller(s.character);
  return s;
}

// A plan that first shortens the walk's step to stand-still length.
void add_slow_down(Scenario* s) {
  for (double length : {0.3, 0.15, 0.0}) s->footstep_plan.emplace_back(length, 0.2);
}

// A stop in two steps out of the walk (0.25, 0.12 m), then a step on the spot.
void add_fast_stop(Scenario* s) {
  for (double length : {0.25, 0.12, 0.0}) s->footstep_plan.emplace_back(length, 0.2);
}

}  // namespace

TEST_CASE("footstep walk: a 20-step plan of wandering lengths and widths lands within 3 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = footstep_walk(backend, 22.0);
  for (int k = 0; k < 20; ++k)  // lengths 0.25-0.5 m, widths 0.15-0.25 m, out of phase
    s.footstep_plan.emplace_back(0.375 + 0.125 * std::sin(2.0 * M_PI * k / 10.0),
                                 0.2 + 0.05 * std::cos(2.0 * M_PI * k / 7.0));
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 20);
  INFO("median " << median(e) << " m, largest " << largest(e) << " m");
  CHECK(median(e) <= 0.015);
  CHECK(largest(e) <= 0.03);
}

TEST_CASE("footstep walk: backward steps of 0.2 m, sideways 0.4 m and a 180 degree turn on the spot", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const int plan = GENERATE(0, 1, 2);
  INFO("backend " << backend << ", plan " << plan);
  Scenario s = footstep_walk(backend, 16.0);
  add_slow_down(&s);
  const std::size_t entry = s.footstep_plan.size();
  if (plan == 0) {
    for (double length : {-0.1, -0.2, -0.2, -0.2, -0.2, -0.2, -0.2, -0.1, 0.0}) s.footstep_plan.emplace_back(length, 0.2);
  } else if (plan == 1) {  // one foot steps out 0.1 m, the other closes: four times
    for (int k = 0; k < 4; ++k) {
      s.footstep_plan.emplace_back(0.0, 0.3);
      s.footstep_plan.emplace_back(0.0, 0.2);
    }
  } else {
    s.footstep_plan.resize(entry + 8, Eigen::Vector2d(0.0, 0.2));
    s.footstep_turns.assign(entry, 0.0);
    s.footstep_turns.resize(entry + 8, M_PI / 8.0);
  }
  s.footstep_plan.emplace_back(0.15, 0.2);  // and walks on
  if (!s.footstep_turns.empty()) s.footstep_turns.push_back(0.0);
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == s.footstep_plan.size());
  INFO("largest miss " << largest(e) << " m, median " << median(e) << " m");
  CHECK(median(e) <= 0.015);
  // Turning on the spot, the foot that turns inward lands 2-3 cm off on ODE
  // (0.3-0.4 cm on Bullet): the bar there is 4 cm, elsewhere 3 cm.
  CHECK(largest(e) <= (plan == 2 ? 0.04 : 0.03));
  // The plan did what it says: where the last plan step landed relative to the first after the entry.
  std::vector<Eigen::Vector3d> landed_W;
  for (const Footstep& f : r.footsteps)
    if (f.target_W) landed_W.push_back(f.p_W);
  const Eigen::Vector3d moved = landed_W.back() - landed_W[entry - 1];
  if (plan == 0) CHECK(moved.x() < -1.0);
  if (plan == 1) {  // the same foot before and after the eight sideways steps
    const Eigen::Vector3d sideways = landed_W[entry + 7] - landed_W[entry - 1];
    CHECK(std::abs(sideways.y()) > 0.3);
    CHECK(std::abs(sideways.x()) < 0.15);
  }
  if (plan == 2) CHECK(moved.head<2>().norm() < 0.4);
}

// A stop in two steps out of the walk lands the new stance knee bent about
// 1 rad; straightened to the pose's 0.3 rad at once it kicked the pelvis up
// 10 cm, the swing foot could not reach the ground, and the steps on the spot
// after it missed by 5-39 cm and fell on ODE. Opt-in: with the knee's
// straightening limited to 10 rad/s (CapturePointDef::stance_knee_rate) the
// walk lands them, here without the sole's grip (experiments.md, 2026-12-24
// afternoon and late: why it stays opt-in).
TEST_CASE("footstep walk: with the stance knee's straightening rate-limited, a stop in two steps from 0.25 m, then six steps on the spot, lands every step within 1 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = footstep_walk(backend, 12.0);
  s.controller->sole_twist_radius = 0.0;  // the fall as it was, without the sole's grip
  s.controller->capture_point.stance_knee_rate = 10.0;
  add_fast_stop(&s);
  s.footstep_plan.resize(8, Eigen::Vector2d(0.0, 0.2));
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 8);
  INFO("median " << median(e) << " m, largest " << largest(e) << " m");
  CHECK(largest(e) <= 0.01);
}

// The same fast stop, then side steps (0.30 / 0.14 m by turns) either way.
// The ankle has no yaw axis, so the hip's yaw torque reaches the stance sole
// whole; unbounded, it turned the sole 0.4-0.8 rad in a step and these plans
// fell on ODE (WalkControllerDef::sole_twist_radius, 0.03 m shipped).
TEST_CASE("footstep walk: a stop in two steps from 0.25 m, then side steps either way, lands every step within 1 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double side = GENERATE(1.0, -1.0);  // toward the first swing foot, or away from it
  INFO("backend " << backend << ", side " << side);
  Scenario s = footstep_walk(backend, 14.0);
  add_fast_stop(&s);
  for (int k = 0; k < 3; ++k) {
    s.footstep_plan.emplace_back(0.0, side > 0.0 ? 0.3 : 0.14);
    s.footstep_plan.emplace_back(0.0, side > 0.0 ? 0.14 : 0.3);
  }
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 9);
  INFO("median " << median(e) << " m, largest " << largest(e) << " m");
  CHECK(largest(e) <= 0.01);
}

// The steps a planner asks to get round a ball (two plans of the
// footsteps-manoeuvre eval family, seed 1, rounded): short turning steps out
// of the free walk, a stop, turns on the spot and a restart. With the CoP
// kept on the sole shrunk by the load, down to 0.7 of the weight (opt-in,
// CapturePointDef::cop_within_sole, cop_load_floor); the shipped walk misses
// them on ODE (libsoccerbiped/docs/experiments.md, 2026-12-24 evening).
TEST_CASE("footstep walk: with the CoP kept on the sole under load, short turning steps, a stop, turns on the spot and a restart land within 3 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  struct Step { double length, turn; };
  const int plan = GENERATE(0, 1);
  INFO("backend " << backend << ", plan " << plan);
  const std::vector<Step> steps =
      plan == 0 ? std::vector<Step>{{0.25, 0.08}, {0.25, 0.05}, {0.25, 0.08}, {0.25, 0.15}, {0.1, 0.0}, {0.0, 0.0},
                                    {0.0, -0.36}, {0.0, -0.25}, {0.0, -0.31}, {0.15, 0.05}, {0.3, -0.05}, {0.38, -0.03},
                                    {0.23, 0.0}, {0.08, 0.0}, {0.0, 0.0}}
                : std::vector<Step>{{0.24, 0.02}, {0.21, 0.04}, {0.21, -0.02}, {0.21, 0.05}, {0.06, 0.0}, {0.0, 0.0},
                                    {0.0, 0.2}, {0.0, 0.29}, {0.0, 0.22}, {0.15, -0.04}, {0.21, 0.11}, {0.21, 0.0}};
  Scenario s = footstep_walk(backend, 16.0);
  s.controller->capture_point.cop_within_sole = true;
  s.controller->capture_point.cop_load_floor = 0.7;
  for (const Step& k : steps) {
    s.footstep_plan.emplace_back(k.length, 0.2);
    s.footstep_turns.push_back(k.turn);
  }
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == steps.size());
  INFO("largest miss " << largest(e) << " m, median " << median(e) << " m");
  CHECK(median(e) <= 0.015);
  CHECK(largest(e) <= 0.03);
}

// The turning walk, opt-in (CapturePointDef::turn_preview, cop_within_sole).
// A straight step first, so the first turning step is previewed: a turn
// toward the swing side as the walk's first turning step can still fall, and
// 0.25 m steps fall on MuJoCo once in two (libsoccerbiped/docs/experiments.md).
TEST_CASE("footstep walk: with the turn preview and the CoP kept on the sole, 20 steps turning 0.3 rad each land within 2 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double length = GENERATE(0.15, 0.35);
  const double turn = GENERATE(0.3, -0.3);
  INFO("backend " << backend << ", " << length << " m a step turning " << turn << " rad");
  Scenario s = footstep_walk(backend, 25.0);
  s.controller->capture_point.turn_preview = true;
  s.controller->capture_point.cop_within_sole = true;
  s.speeds.push_back(SpeedEvent{3.0, 0.7});
  s.footstep_plan.assign(21, Eigen::Vector2d(length, 0.2));
  s.footstep_plan.front().x() = 0.3;
  s.footstep_turns.assign(21, turn);  // circles of about 0.5 m and 1.2 m radius
  s.footstep_turns.front() = 0.0;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 21);
  INFO("median " << median(e) << " m, largest " << largest(e) << " m");
  CHECK(median(e) <= 0.01);
  CHECK(largest(e) <= 0.02);
}

TEST_CASE("footstep walk: commanded speeds 0.3 and 0.9 m/s met within 5 percent", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double speed = GENERATE(0.3, 0.9);
  INFO("backend " << backend << ", speed " << speed);
  Scenario s = footstep_walk(backend, 60.0);
  s.speed = speed;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(r.mean_speed_along(0.0, 40.0, 60.0) == Approx(speed).epsilon(0.05));
}

TEST_CASE("footstep walk: a plan step out of a leg's reach is refused, naming the step", "[scenario]") {
  Scenario s = footstep_walk("ode", 10.0);
  s.footstep_plan = {{0.3, 0.2}, {2.0, 0.2}};
  CHECK_THROWS_WITH(validate_scenario(s), Catch::Contains("footstep_plan/1") && Catch::Contains("unreachable"));
  s.footstep_plan = {{0.3, 0.2}, {0.3, -0.1}};  // crossing the stance foot
  CHECK_THROWS_WITH(validate_scenario(s), Catch::Contains("footstep_plan/1") && Catch::Contains("cross"));
  s.footstep_plan = {{0.3, 0.2}};
  s.footstep_turns = {0.1, 0.2};
  CHECK_THROWS_WITH(validate_scenario(s), Catch::Contains("footstep_turns"));
}

namespace {

struct TouchOutcome {
  double closest = 1e9;      // the toe's closest approach to the asked point [m]
  double speed_there = 0.0;  // the toe's speed at it [m/s]
  bool fell = false;
};

// Walks the footstep walk at 0.7 m/s; the first step after 6 s is asked to
// pass its toe `ahead` m in front of the stance ankle, in the swing foot's
// lane, at ball-centre height, with `speed` along heading + `direction`; the
// walk then goes on for 3 s.
TouchOutcome swing_touch(const std::string& backend, double ahead, double speed, double direction) {
  const CharacterModel& biped = human_feet_character();
  std::unique_ptr<World> world = backends().create(backend);
  CharacterPose pose = biped.default_pose;
  pose.v_W = Eigen::Vector3d(0.4, 0.25, 0.0);
  const CharacterId id = world->add_character(biped, pose);
  constexpr double dt = 1.0 / 2000.0;
  const WalkController walk(biped, capture_point_walk_controller(biped), dt);
  WalkMemory memory = walk.initial_memory();
  WalkCommand command;
  command.speed = 0.7;
  CharacterState state;
  std::vector<Eigen::Vector3d> tau(biped.joints.size());
  std::optional<int> touch_step;
  Eigen::Vector3d p_touch_W = Eigen::Vector3d::Zero();
  int toe = -1;
  TouchOutcome out;
  double end_time = 1e9;
  while (state.time < end_time) {
    world->read_character_state(id, &state);
    const GaitStatus g = walk.status(memory);
    if (!touch_step && state.time > 6.0 && g.phase < 0.01 && g.steps_taken > 0) {
      touch_step = g.steps_taken;
      toe = biped.body_index(g.swing == Side::kLeft ? "lToes" : "rToes");
      const double h = g.heading_reference;
      const Eigen::Vector2d forward(std::cos(h), std::sin(h)), left(-std::sin(h), std::cos(h));
      const double lane = g.swing == Side::kLeft ? 0.2 : -0.2;  // the swing foot's lane at the walk's width [m]
      const Eigen::Vector2d p =
          state.joints[walk.legs().ankle_of(g.stance)].anchor_W.head<2>() + ahead * forward + lane * left;
      p_touch_W = Eigen::Vector3d(p.x(), p.y(), 0.11);
      SwingTouch t;
      t.p_W = p_touch_W;
      t.v_W = speed * Eigen::Vector3d(std::cos(h + direction), std::sin(h + direction), 0.0);
      command.swing_touch = t;
      end_time = state.time + 3.0;
    }
    if (touch_step && g.steps_taken != *touch_step) command.swing_touch.reset();
    walk.compute(state, command, memory, tau.data());
    world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    world->step(dt);
    world->read_character_state(id, &state);
    if (command.swing_touch) {
      const BodyState& b = state.bodies[toe];
      const double d = (b.p_WB - p_touch_W).norm();
      if (d < out.closest) {
        out.closest = d;
        out.speed_there = b.v_WB.norm();
      }
    }
    if (check_fall(biped, state).fell) {
      out.fell = true;
      break;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("footstep walk: a swing touch passes within 2 cm at the asked speed, and the walk goes on", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  struct Case { double ahead, speed, direction; };
  const Case c = GENERATE(Case{0.1, 0.5, 0.0}, Case{0.2, 1.0, 0.4}, Case{0.3, 1.5, -0.4}, Case{0.2, 1.5, 0.0});
  INFO("backend " << backend << ": " << c.ahead << " m ahead at " << c.speed << " m/s, direction " << c.direction);
  const TouchOutcome t = swing_touch(backend, c.ahead, c.speed, c.direction);
  INFO("closest " << t.closest << " m at " << t.speed_there << " m/s");
  CHECK_FALSE(t.fell);
  CHECK(t.closest <= 0.02);
  CHECK(t.speed_there == Approx(c.speed).margin(0.2));
}
