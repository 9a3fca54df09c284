// Contract: the penalty foot contact on every backend — a body kept off the
// engine's ground, the core's forces applied where they act, and the same
// resting depth on every engine. (The biped carried by it: the scenario tests.)

#include <map>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "contract_backends.hpp"
#include "test_models.hpp"

using namespace soccerbiped;
using soccerbiped::contract::backend_names;
using soccerbiped::contract::backends;

namespace {

constexpr double kDt = 1.0 / 2000.0;
constexpr double kGravity = 9.8;  // [m/s²], the world default

// A 10 kg foot-sized box with the four corners of its sole as contact points,
// dropped from 5 cm. (Heavier than a foot, so that the resting depth is a
// quarter of a millimetre rather than microns.)
CharacterModel foot_box_model() {
  return parse_character(R"({
    "schema": "soccerbiped.character/1", "name": "foot box",
    "penalty_contact": {"k_normal": 100000, "d_normal": 500, "mu": 0.8, "k_tangent": 50000, "d_tangent": 300},
    "bodies": [{"name": "sole", "mass": 10.0, "inertia": [0.0047, 0.0177, 0.0193], "foot": "left",
                "shapes": [{"type": "box", "min": [-0.07, -0.03, -0.02], "max": [0.07, 0.03, 0.02]}],
                "contact_points": [[-0.07, -0.03, -0.02], [-0.07, 0.03, -0.02], [0.07, -0.03, -0.02], [0.07, 0.03, -0.02]]}],
    "joints": [],
    "default_pose": {"root_position": [0, 0, 0.07]}
  })", "foot_box.json");
}

// The mean depth of the box's points below the plane after `seconds` [m].
double resting_depth(const std::string& backend, double seconds) {
  auto world = backends().create(backend);
  const CharacterModel m = foot_box_model();
  const CharacterId id = world->add_character(m, m.default_pose);
  PenaltyGround ground(world.get(), id, m);
  CharacterState s;
  world->read_character_state(id, &s);
  for (int i = 0; i < static_cast<int>(seconds / kDt); ++i) {
    ground.apply(s);
    world->step(kDt);
    world->read_character_state(id, &s);
    ground.report_into(&s);
  }
  double depth = 0.0;
  for (const PenaltyPoint& p : ground.points()) depth -= p.p_W.z();
  return depth / static_cast<double>(ground.points().size());
}

}  // namespace

TEST_CASE("a body kept off the ground falls through it — other bodies and the ball still rest on it") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend);
  const CharacterModel box = soccerbiped::testing::single_body_model();
  CharacterPose low = box.default_pose;
  low.p_WR = Eigen::Vector3d(0, 0, 0.2);
  const CharacterId kept = world->add_character(box, low);
  low.p_WR.x() = 1.0;
  const CharacterId sinking = world->add_character(box, low);
  world->set_ground_contact(sinking, 0, false);
  BallState b0;
  b0.p_WBl = Eigen::Vector3d(-1.0, 0.0, 0.3);
  const BallId ball = world->add_ball(BallParams{}, b0);
  for (int i = 0; i < 2000; ++i) world->step(kDt);  // 1 s
  CharacterState s;
  world->read_character_state(kept, &s);
  CHECK(s.bodies[0].p_WB.z() == Approx(0.1).margin(0.005));  // resting on its 0.1 m half height
  CHECK(s.bodies[0].contact.touches_ground);
  world->read_character_state(sinking, &s);
  CHECK(s.bodies[0].p_WB.z() < -3.0);  // 1 s of free fall from 0.2 m
  CHECK_FALSE(s.bodies[0].contact.touches_ground);
  CHECK(world->ball_state(ball).p_WBl.z() == Approx(BallParams{}.radius).margin(0.005));
  CHECK_THROWS_AS(world->set_ground_contact(sinking, 3, false), DataError);
}

TEST_CASE("a dropped foot box settles at the depth the penalty stiffness predicts, the same on every engine") {
  const CharacterModel m = foot_box_model();
  const double predicted = m.total_mass() * kGravity / (4.0 * m.penalty_contact.k_normal);  // [m], 0.245 mm
  std::map<std::string, double> depth;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    depth[backend] = resting_depth(backend, 2.0);
    CHECK(depth[backend] == Approx(predicted).epsilon(0.05));
  }
  for (const auto& [backend, d] : depth) {
    INFO("backend " << backend << " against " << depth.begin()->first);
    CHECK(d == Approx(depth.begin()->second).epsilon(0.02));
  }
}

namespace soccerbiped::contract::anchors {
int penalty() { return 1; }
}  // namespace soccerbiped::contract::anchors
