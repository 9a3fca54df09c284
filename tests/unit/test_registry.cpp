// The backend registry, with a stand-in factory (no engine).

#include <catch2/catch.hpp>

#include "soccerbiped/backend_registry.hpp"
#include "soccerbiped/data_error.hpp"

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
