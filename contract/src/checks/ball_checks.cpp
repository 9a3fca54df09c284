// Contract: the ball bounces and rolls the same way on every backend, with
// the documented restitution and rolling resistance.

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <catch2/catch.hpp>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/world/engine_error.hpp"
#include "ball_drop.hpp"
#include "contract_backends.hpp"

using namespace soccerbiped;
using soccerbiped::contract::backend_names;
using soccerbiped::contract::backends;

namespace {

constexpr double kDt = 1.0 / 2000.0;

// Height of the ball's lowest point at the top of its first bounce [m].
double first_bounce_height(const std::string& backend, double drop_height) {
  auto world = backends().create(backend);
  return soccerbiped::testing::first_bounce_height(*world, drop_height);
}

struct Roll {
  Eigen::Vector3d rest;  // where the ball stopped [m]
  double time;           // when [s]
};

Roll roll(const std::string& backend, const Eigen::Vector3d& v0) {
  auto world = backends().create(backend);
  BallParams params;
  BallState s0;
  s0.p_WBl = Eigen::Vector3d(0, 0, params.radius);
  s0.v_WBl = v0;
  s0.w_WBl = rolling_angular_velocity(v0, params.radius);
  const BallId ball = world->add_ball(params, s0);
  for (int i = 0; i < 60000; ++i) {
    world->step(kDt);
    const BallState s = world->ball_state(ball);
    if (i > 100 && s.v_WBl.head<2>().norm() < 1e-3) return {s.p_WBl, world->time()};
  }
  return {world->ball_state(ball).p_WBl, world->time()};
}

}  // namespace

TEST_CASE("a dropped ball's first bounce matches the documented restitution") {
  const WorldConfig defaults;
  const double e = defaults.ball_ground.restitution;
  std::map<std::string, double> heights;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    // Ball centre released at 1 m: its bottom falls 0.89 m.
    const double drop = 1.0 - BallParams{}.radius;
    const double h = first_bounce_height(backend, drop);
    heights[backend] = h;
    CHECK(h == Approx(e * e * drop).epsilon(0.05));
  }
  for (const auto& [a, ha] : heights)
    for (const auto& [b, hb] : heights) CHECK(ha == Approx(hb).epsilon(0.05));
}

TEST_CASE("a ball rolling at 3 m/s stops where the rolling resistance says, on every engine") {
  const BallParams p;
  const double a = p.rolling_resistance * 9.8 / (p.radius * (1.0 + p.inertia_factor));
  const double expected = 3.0 * 3.0 / (2.0 * a);
  std::map<std::string, double> distances;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    const Roll r = roll(backend, Eigen::Vector3d(3.0, 0, 0));
    distances[backend] = r.rest.x();
    CHECK(r.rest.x() == Approx(expected).epsilon(0.05));
    CHECK(std::abs(r.rest.y()) < 0.01);
  }
  for (const auto& [x, dx] : distances)
    for (const auto& [y, dy] : distances) CHECK(dx == Approx(dy).epsilon(0.05));
}

TEST_CASE("a ball launched diagonally keeps its heading") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const Eigen::Vector3d v0(2.4, 1.8, 0.0);
  const Roll r = roll(backend, v0);
  const double heading_change = std::atan2(r.rest.y(), r.rest.x()) - std::atan2(v0.y(), v0.x());
  CHECK(std::abs(heading_change) < M_PI / 180.0);
  CHECK(r.rest.head<2>().norm() > 5.0);
}

TEST_CASE("a ball rolled into a static box bounces back, and the contact is reported") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend);
  StaticBox wall;
  wall.center_W = Eigen::Vector3d(2.0, 0.0, 0.5);
  wall.half_extents = Eigen::Vector3d(0.1, 1.0, 0.5);
  world->add_static_box(wall);
  BallParams params;
  BallState s0;
  s0.p_WBl = Eigen::Vector3d(0, 0, params.radius);
  s0.v_WBl = Eigen::Vector3d(3.0, 0, 0);
  s0.w_WBl = rolling_angular_velocity(s0.v_WBl, params.radius);
  const BallId ball = world->add_ball(params, s0);
  bool touched = false;
  double max_x = 0.0;
  for (int i = 0; i < 4000; ++i) {  // 2 s
    world->step(kDt);
    const BallState s = world->ball_state(ball);
    touched |= s.contact.touches_other && s.contact.from_other_W.x() < 0;
    max_x = std::max(max_x, s.p_WBl.x());
  }
  const BallState end = world->ball_state(ball);
  CHECK(touched);
  CHECK(max_x < 1.9 - params.radius + 0.01);  // it never entered the wall
  CHECK(end.p_WBl.x() < 1.5);                 // and came back
  CHECK(end.v_WBl.x() < 0.0);
}

namespace {

// A kicked ball: it leaves the foot with some velocity and spin, rolls out.
struct Launch {
  Eigen::Vector3d rest_W;     // where it stopped [m]
  bool force_while_airborne;  // a ground force was reported with the ball off the ground
};

Launch launch(const std::string& backend, const Eigen::Vector3d& v0_W, const Eigen::Vector3d& w0_W) {
  auto world = backends().create(backend);
  const BallParams params;
  BallState s0;
  s0.p_WBl = Eigen::Vector3d(0, 0, params.radius);
  s0.v_WBl = v0_W;
  s0.w_WBl = w0_W;
  const BallId ball = world->add_ball(params, s0);
  Launch out{s0.p_WBl, false};
  for (int i = 0; i < 60000; ++i) {
    world->step(kDt);
    const BallState s = world->ball_state(ball);
    out.rest_W = s.p_WBl;
    if (s.p_WBl.z() > params.radius + 2e-4 && s.contact.from_ground_W.norm() > 0) out.force_while_airborne = true;
    if (i > 100 && s.v_WBl.head<2>().norm() < 1e-3) break;
  }
  return out;
}

// Straight ahead (+x) at 4.5 m/s, rising at `v_up`, spinning about y.
Launch launch_ahead(const std::string& backend, double v_up, double spin) {
  return launch(backend, Eigen::Vector3d(4.5, 0, v_up), Eigen::Vector3d(0, spin, 0));
}

}  // namespace

TEST_CASE("a ball that hops off the kick keeps its backspin, on every engine") {
  // Bullet once kept reporting the bounce's ground force through the hop, and
  // the rolling resistance (ρ·N) then took the spin off a ball in the air.
  std::map<std::string, double> hop_rest;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    const Launch flat = launch_ahead(backend, 0.0, -24.0);
    const Launch hop = launch_ahead(backend, 0.4, -24.0);
    const Launch hop_no_spin = launch_ahead(backend, 0.4, 0.0);
    CHECK_FALSE(hop.force_while_airborne);
    CHECK_FALSE(hop_no_spin.force_while_airborne);
    // A 4 cm hop barely changes the roll-out; backspin still shortens it a lot.
    CHECK(hop.rest_W.x() == Approx(flat.rest_W.x()).epsilon(0.1));
    CHECK(hop.rest_W.x() < 0.8 * hop_no_spin.rest_W.x());
    hop_rest[backend] = hop.rest_W.x();
  }
  for (const auto& [a, da] : hop_rest)
    for (const auto& [b, db] : hop_rest) CHECK(da == Approx(db).epsilon(0.03));
}

TEST_CASE("a ball sliding with sidespin curves the same whatever its heading in the world") {
  // Friction is laid along the slip on every engine. ODE's default friction box
  // sits on the world axes, and this ball's sideways drift was 0.37 m heading
  // along x, 0.64 m at 0.5 rad and 0.20 m at 45°.
  std::map<std::string, Eigen::Vector2d> along_x;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    std::vector<Eigen::Vector2d> rests;  // (along, lateral) in the launch frame [m]
    for (const double heading : {0.0, 0.5, 0.785}) {
      const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0), left(-std::sin(heading), std::cos(heading), 0);
      // Backspin and sidespin, as a kick leaves it.
      const Eigen::Vector3d p_W = launch(backend, 4.5 * forward, -24.0 * left + 6.0 * forward).rest_W;
      rests.emplace_back(p_W.dot(forward), p_W.dot(left));
    }
    for (const Eigen::Vector2d& r : rests) {
      CHECK(r.x() == Approx(rests[0].x()).margin(0.01));
      CHECK(r.y() == Approx(rests[0].y()).margin(0.01));
    }
    CHECK(rests[0].y() < -0.1);  // the sidespin does curve it
    along_x[backend] = rests[0];
  }
  for (const auto& [a, ra] : along_x)
    for (const auto& [b, rb] : along_x) {
      CHECK(ra.x() == Approx(rb.x()).epsilon(0.02));
      CHECK(ra.y() == Approx(rb.y()).margin(0.06));
    }
}

TEST_CASE("a state that has left the numbers never ends the process: step returns or throws EngineError") {
  for (const std::string& backend : backend_names()) {
    DYNAMIC_SECTION(backend) {
      auto world = backends().create(backend);
      BallParams params;
      BallState s0;
      s0.p_WBl = Eigen::Vector3d(0, 0, params.radius);
      s0.v_WBl = Eigen::Vector3d(std::nan(""), 0, 0);
      s0.w_WBl = Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0);
      const BallId ball = world->add_ball(params, s0);
      int engine_errors = 0;
      for (int i = 0; i < 20 && engine_errors == 0; ++i) {
        try {
          world->step(kDt);
        } catch (const EngineError&) {
          ++engine_errors;  // the world is unusable now: stop stepping it
        }
      }
      // Reaching here is the point (ODE used to abort the process); the
      // backend says what happened either way.
      if (engine_errors == 0) CHECK_FALSE(world->ball_state(ball).v_WBl.allFinite());
      else CHECK(engine_errors == 1);
    }
  }
}

namespace soccerbiped::contract::anchors {
int ball() { return 1; }
}  // namespace soccerbiped::contract::anchors
