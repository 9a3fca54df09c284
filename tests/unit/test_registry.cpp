// The backend registry, with a stand-in factory (no engine), and the scenario
// checks that run before a backend is asked for a world.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/scenario_run.hpp"

using namespace soccerbiped;
using Catch::Matchers::Equals;

TEST_CASE("an empty registry says what it has") {
  BackendRegistry r;
  CHECK(r.names().empty());
  CHECK_THROWS_WITH(r.create("ode"), Equals("backend: ode: unknown backend (built: none)"));
}

TEST_CASE("the registry lists and creates what was registered") {
  BackendRegistry r;
  int calls = 0;
  r.add("first", [&](const WorldConfig&) {
    ++calls;
    return std::unique_ptr<World>();
  });
  r.add("second", [&](const WorldConfig&) { return std::unique_ptr<World>(); });
  CHECK(r.names() == std::vector<std::string>{"first", "second"});
  CHECK(r.contains("second"));
  CHECK_FALSE(r.contains("third"));
  r.create("first");
  CHECK(calls == 1);
  CHECK_THROWS_WITH(r.create("physx"), Equals("backend: physx: unknown backend (built: first, second)"));
}

TEST_CASE("world config validation names the field") {
  WorldConfig c;
  c.validate();
  c.ball_ground.restitution = 1.5;
  CHECK_THROWS_WITH(c.validate(), Equals("world config: ball_ground.restitution: must be in [0, 1], got 1.5"));
  c = WorldConfig{};
  c.solver_iterations = 0;
  CHECK_THROWS_AS(c.validate(), DataError);
}

TEST_CASE("a scenario's commands are checked before any engine is asked for a world") {
  BackendRegistry none;  // validation must fail first, naming the field
  Scenario s;
  s.backend = "ode";
  const auto error_of = [&](const Scenario& bad) {
    try {
      ScenarioRun run(bad, none);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of(s), Catch::Matchers::StartsWith("backend: ode: unknown backend"));  // valid: reaches the registry
  Scenario late = s;
  late.speeds = {{4.0, 1.0}, {-1.0, 1.0}};
  CHECK_THAT(error_of(late), Equals("scenario: speeds/1: time must be >= 0, got -1"));
  Scenario fast = s;
  fast.speeds = {{4.0, 3.5}};
  CHECK_THAT(error_of(fast), Equals("scenario: speeds/0: must be in [0, 3] m/s, got 3.5"));
  Scenario sideways = s;
  sideways.lateral_speeds = {{2.0, -1.5}};
  CHECK_THAT(error_of(sideways), Equals("scenario: lateral_speeds/0: must be in [-1, 1] m/s, got -1.5"));
  Scenario turn = s;
  turn.headings = {{2.0, std::nan("")}};
  CHECK_THAT(error_of(turn), Equals("scenario: headings/0: heading must be within ±12.57 rad (radians, not degrees), got nan"));
  turn.headings = {{2.0, 90.0}};  // degrees by mistake
  CHECK_THAT(error_of(turn), Equals("scenario: headings/0: heading must be within ±12.57 rad (radians, not degrees), got 90"));
  turn.headings = {{2.0, -12.5}};  // two turns less a bit: still a heading
  CHECK_THAT(error_of(turn), Catch::Matchers::StartsWith("backend: ode: unknown backend"));
  Scenario facing = s;
  facing.command.heading = 1e300;
  CHECK_THAT(error_of(facing), Equals("scenario: heading: must be within ±12.57 rad (radians, not degrees), got 1e+300"));
  Scenario stiff = s;
  stiff.gain_scale = 1e9;
  CHECK_THAT(error_of(stiff), Equals("scenario: gain_scale: must be in (0, 100], got 1000000000"));
  Scenario far = s;
  far.skill = ScenarioSkill::kDribble;
  far.ball = BallRelease{};
  far.ball->p_W = Eigen::Vector2d(2000.0, 0.0);
  far.goal = GoalDef{};
  CHECK_THAT(error_of(far), Catch::Matchers::StartsWith("--ball: (2e+03, 0) m is off any field"));
}
