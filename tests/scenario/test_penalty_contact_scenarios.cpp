// Scenario tests with the seed's penalty foot contact (--contact penalty):
// the same walks, kick and dribble as with the engines' contact, on every
// backend, and the two engines driven by one law agreeing closely.

#include <map>

#include <catch2/catch.hpp>

#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "test_backends.hpp"

using namespace soccerbiped;
using soccerbiped::testing::backend_names;
using soccerbiped::testing::backends;

namespace {

Scenario penalty_walk(const std::string& backend, double duration) {
  Scenario s;
  s.backend = backend;
  s.duration = duration;
  s.contact = ContactModel::kPenalty;
  return s;
}

Scenario penalty_soccer(const std::string& backend, ScenarioSkill skill, Eigen::Vector2d ball, Eigen::Vector2d goal) {
  Scenario s = penalty_walk(backend, skill == ScenarioSkill::kKick ? 30.0 : 60.0);
  s.name = skill == ScenarioSkill::kKick ? "kick" : "dribble";
  s.skill = skill;
  s.ball = BallRelease{ball, Eigen::Vector2d::Zero()};
  GoalDef g;
  g.center_W = goal;
  s.goal = g;
  return s;
}

}  // namespace

TEST_CASE("penalty contact: the default and the 4-state walks go 120 s", "[scenario][penalty]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const bool four_state = GENERATE(false, true);
  INFO("backend " << backend << (four_state ? ", 4-state walk" : ", default walk"));
  Scenario s = penalty_walk(backend, 120.0);
  if (four_state) s.controller = parse_walk_controller(four_state_walk_controller_json(), "walk4.json", default_character());
  const ScenarioReport r = run_scenario(s, backends());
  CHECK(r.contact == "penalty");
  CHECK_FALSE(r.fell);
  CHECK(r.sim_time == Approx(120.0));
  CHECK(r.distance > 80.0);
  CHECK(r.warnings.empty());  // the default law is stable at 2 kHz
}

TEST_CASE("penalty contact: commanded speeds are met within 10 percent", "[scenario][penalty]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double speed = GENERATE(0.5, 1.0, 1.3);
  INFO("backend " << backend << ", speed " << speed);
  Scenario s = penalty_walk(backend, 60.0);
  s.speed = speed;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(r.mean_speed_along(0.0, 40.0, 60.0) == Approx(speed).epsilon(0.10));
}

TEST_CASE("penalty contact: stepping in place, the feet carry the weight within 1 percent", "[scenario][penalty]") {
  // The walk at speed 0 for 20 s; the vertical ground force averaged over the
  // last 15 s (whole steps, so the COM's vertical acceleration averages out).
  // Measured: 882.0 N on both engines against m·g = 882 N. (A PD statue, as the
  // contract suite stands on engine contact, topples within a second on the
  // penalty feet: libsoccerbiped/docs/experiments.md.)
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = penalty_walk(backend, 20.0);
  s.speed = 0.0;
  ScenarioRun run(s, backends());
  double sum_fz = 0.0;
  int n = 0;
  while (!run.finished()) {
    run.step();
    if (run.time() < 5.0) continue;
    sum_fz += run.state().foot_grf_W[0].z() + run.state().foot_grf_W[1].z();
    ++n;
  }
  REQUIRE_FALSE(run.report().fell);
  CHECK(sum_fz / n == Approx(run.model().total_mass() * 9.8).epsilon(0.01));
  // The forces the snapshot reports are the penalty model's, point by point.
  Eigen::Vector3d points_W = Eigen::Vector3d::Zero();
  for (const PenaltyPoint& p : run.penalty_ground()->points()) points_W += p.f_W;
  const Eigen::Vector3d feet_W = run.state().foot_grf_W[0] + run.state().foot_grf_W[1];
  CHECK((points_W - feet_W).norm() == Approx(0.0).margin(1e-9));
}

TEST_CASE("penalty contact: the engines driven by one law walk alike", "[scenario][penalty]") {
  // The default walk, 60 s: mean speed and step length on every engine
  // within 1% of each other (measured over 120 s: equal to 0.01%, the walks
  // ending 1 mm apart; with the engines' own contact the step lengths differ
  // by 0.4% and the walks end 0.16 m apart, RESULTS-penalty-contact.md).
  std::map<std::string, ScenarioReport> reports;
  for (const std::string& backend : backend_names()) reports.emplace(backend, run_scenario(penalty_walk(backend, 60.0), backends()));
  const ScenarioReport& first = reports.begin()->second;
  for (const auto& [backend, r] : reports) {
    INFO("backend " << backend << " against " << reports.begin()->first);
    REQUIRE_FALSE(r.fell);
    CHECK(r.mean_speed == Approx(first.mean_speed).epsilon(0.01));
    CHECK(r.distance / r.steps_taken == Approx(first.distance / first.steps_taken).epsilon(0.01));
  }
}

TEST_CASE("penalty contact: the default kick and the default dribble score", "[scenario][soccer][penalty]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const ScenarioReport kick = run_scenario(penalty_soccer(backend, ScenarioSkill::kKick, {3.0, 0.0}, {14.0, 0.0}), backends());
  CHECK_FALSE(kick.fell);
  REQUIRE(kick.goal);
  CHECK(kick.goal->scored);
  const ScenarioReport dribble =
      run_scenario(penalty_soccer(backend, ScenarioSkill::kDribble, {1.5, 0.0}, {21.5, 0.0}), backends());
  CHECK_FALSE(dribble.fell);
  REQUIRE(dribble.goal);
  CHECK(dribble.goal->scored);
  REQUIRE(dribble.ball);
  CHECK(dribble.ball->touches >= 3);
}

TEST_CASE("penalty contact: a character without contact points is refused, naming the option", "[scenario][penalty]") {
  Scenario s = penalty_walk(backend_names().front(), 1.0);
  s.character = default_character();
  for (BodyDef& b : s.character.bodies) b.contact_points_B.clear();
  CHECK_THROWS_WITH(run_scenario(s, backends()), Catch::Matchers::Contains("--contact: penalty: character 'biped90' has no contact points"));
}
