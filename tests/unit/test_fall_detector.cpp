// The fall detector and its blow-up check on hand-made snapshots (no engine).

#include <cmath>
#include <optional>
#include <string>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/sim/fall_detector.hpp"
#include "soccerbiped/model/kinematics.hpp"

using namespace soccerbiped;

TEST_CASE("a blown-up snapshot is named by body and reported as such by the fall check") {
  const CharacterModel& m = default_character();
  const auto poses = forward_kinematics(m, m.default_pose);
  CharacterState s;
  s.resize_for(m);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    s.bodies[i].p_WB = poses[i].p_WB;
    s.bodies[i].q_WB = poses[i].q_WB;
    s.bodies[i].v_WB = Eigen::Vector3d(1.0, 0, 0);  // walking
  }
  CHECK_FALSE(check_blow_up(m, s));
  CHECK_FALSE(check_fall(m, s).fell);
  const int shin = m.body_index("rLowerLeg");
  s.bodies[shin].v_WB = Eigen::Vector3d(0, 49.0, 0);  // fast, but within the limit
  CHECK_FALSE(check_blow_up(m, s));
  s.bodies[shin].v_WB = Eigen::Vector3d(0, 51.0, 0);
  CHECK(check_blow_up(m, s) == std::optional<std::string>("rLowerLeg moves at 51 m/s (a character body stays below 50 m/s)"));
  s.bodies[shin].v_WB.setZero();
  s.bodies[shin].w_WB = Eigen::Vector3d(0, 0, 1200.0);
  CHECK_THAT(*check_blow_up(m, s), Catch::Matchers::StartsWith("rLowerLeg spins at 1.2e+03 rad/s"));
  s.bodies[shin].w_WB.setZero();
  s.bodies[0].p_WB.x() = std::nan("");
  const FallCheck fall = check_fall(m, s);
  CHECK(fall.fell);
  CHECK(fall.blew_up);
  CHECK(fall.reason == "the simulation blew up: " + m.bodies[0].name + " has a non-finite state");
}
