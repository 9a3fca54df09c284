// Contract: the world's rules every backend keeps (world/world.hpp) — a ball
// at rest stays at rest, a character rests on a static box and reports it,
// and a ball added mid-run is the same ball as one added at the start.

#include <catch2/catch.hpp>

#include "soccerbiped/model/ball.hpp"
#include "ball_drop.hpp"
#include "contract_backends.hpp"
#include "test_models.hpp"

using namespace soccerbiped;
using soccerbiped::contract::backend_names;
using soccerbiped::contract::backends;

namespace {

constexpr double kDt = 1.0 / 2000.0;

// The apex of a ball's first bounce above the ground [m], dropped from 1 m
// after `steps_before` steps of an empty world.
double bounce_apex(const std::string& backend, int steps_before) {
  auto world = backends().create(backend);
  for (int i = 0; i < steps_before; ++i) world->step(kDt);
  return soccerbiped::testing::first_bounce_height(*world, 1.0, 0.3, -0.2);
}

}  // namespace

TEST_CASE("a ball at rest on the field stays at rest") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend);
  const BallParams params;
  BallState s0;
  s0.p_WBl = Eigen::Vector3d(1.0, 2.0, params.radius);
  const BallId ball = world->add_ball(params, s0);
  for (int i = 0; i < 10000; ++i) world->step(kDt);  // 5 s
  const BallState s = world->ball_state(ball);
  CHECK((s.p_WBl - s0.p_WBl).norm() < 1e-3);  // [m]
  CHECK(s.v_WBl.norm() < 1e-3);              // [m/s]
  CHECK(s.w_WBl.norm() < 1e-2);              // [rad/s]
  CHECK(s.contact.touches_ground);
  CHECK(s.contact.from_ground_W.z() == Approx(params.mass * 9.8).epsilon(0.01));
}

TEST_CASE("a character body dropped on a static box rests on it and reports the box as 'other'") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend);
  StaticBox table;
  table.center_W = Eigen::Vector3d(0.0, 0.0, 0.25);
  table.half_extents = Eigen::Vector3d(0.5, 0.5, 0.25);
  world->add_static_box(table);
  const CharacterModel box = soccerbiped::testing::single_body_model();  // 2 kg, 0.2 m cube
  CharacterPose pose = box.default_pose;
  pose.p_WR = Eigen::Vector3d(0.0, 0.0, 0.8);
  const CharacterId id = world->add_character(box, pose);
  CharacterState s;
  for (int i = 0; i < 4000; ++i) {  // 2 s
    world->step(kDt);
    world->read_character_state(id, &s);
  }
  CHECK(s.bodies[0].p_WB.z() == Approx(0.5 + 0.1).margin(0.005));  // on the table's top, not the field
  CHECK(s.bodies[0].contact.touches_other);
  CHECK_FALSE(s.bodies[0].contact.touches_ground);
  CHECK(s.bodies[0].contact.from_other_W.z() == Approx(box.total_mass() * 9.8).epsilon(0.02));
}

TEST_CASE("a ball added mid-run bounces as one added at the start") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const double at_start = bounce_apex(backend, 0);
  const double mid_run = bounce_apex(backend, 3000);
  CHECK(at_start > 0.2);  // a bounce, not a thud
  CHECK(mid_run == Approx(at_start).epsilon(0.01));
}

namespace soccerbiped::contract::anchors {
int world_rules() { return 1; }
}  // namespace soccerbiped::contract::anchors
