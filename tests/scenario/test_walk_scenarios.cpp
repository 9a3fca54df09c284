// Scenario tests: the real walk controller on every backend, for tens of
// seconds of simulated time, asserting the outcomes (never wall time).

#include <algorithm>
#include <array>
#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report_json.hpp"
#include "soccerbiped/sim/report.hpp"
#include "footstep_misses.hpp"
#include "test_backends.hpp"

using namespace soccerbiped;
using soccerbiped::testing::backend_names;
using soccerbiped::testing::backends;
using soccerbiped::testing::footstep_misses;
using soccerbiped::testing::median;

namespace {

Scenario walk(const std::string& backend, double duration) {
  Scenario s;
  s.backend = backend;
  s.duration = duration;
  return s;
}

// First time after t0 at which the pelvis heading is within `tolerance` of `target`.
double settle_time(const ScenarioReport& r, double t0, double target, double tolerance) {
  for (const WalkSample& s : r.samples)
    if (s.time >= t0 && std::abs(wrap_angle(s.heading - target)) < tolerance) return s.time - t0;
  return 1e9;
}

}  // namespace

TEST_CASE("the default walk goes 120 s without falling", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const ScenarioReport r = run_scenario(walk(backend, 120.0), backends());
  CHECK_FALSE(r.fell);
  CHECK(r.sim_time == Approx(120.0));
  CHECK(r.steps_taken > 200);
  CHECK(r.distance > 80.0);  // it walks forward, not in place
}

TEST_CASE("commanded speeds are met within 10 percent", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double speed = GENERATE(0.5, 1.0, 1.3);
  INFO("backend " << backend << ", speed " << speed);
  Scenario s = walk(backend, 60.0);
  s.speed = speed;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(r.mean_speed_along(0.0, 40.0, 60.0) == Approx(speed).epsilon(0.10));
}

TEST_CASE("heading changes of +90 and -180 degrees settle within 8 s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 40.0);
  s.headings = {{10.0, M_PI / 2}, {22.0, -M_PI / 2}};
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const double tol = 10.0 * M_PI / 180.0;
  CHECK(settle_time(r, 10.0, M_PI / 2, tol) <= 8.0);
  CHECK(settle_time(r, 22.0, -M_PI / 2, tol) <= 8.0);
  // And it walks that way afterwards, not just facing it.
  CHECK(r.mean_speed_along(-M_PI / 2, 32.0, 40.0) > 0.7);
}

TEST_CASE("a 180 degree turn while walking runs at 1 rad/s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 25.0);
  s.headings = {{10.0, M_PI}};
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  // π rad within 10° in at most π/1.0 + 0.5 s: an average of at least ~1 rad/s.
  CHECK(settle_time(r, 10.0, M_PI, 10.0 * M_PI / 180.0) <= M_PI / 1.0 + 0.5);
  CHECK(r.mean_speed_along(M_PI, 17.0, 25.0) > 0.8);
}

TEST_CASE("side steps of 0.2 m left and right: sideways at 0.58 m/s with no forward speed", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const double lateral = GENERATE(0.58, -0.58);
  INFO("backend " << backend << ", sideways " << lateral);
  Scenario s = walk(backend, 25.0);
  s.speed = 0.0;
  s.lateral_speeds = {{8.0, lateral}};
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(r.mean_speed_along(M_PI / 2, 15.0, 25.0) == Approx(lateral).epsilon(0.15));
  CHECK(std::abs(r.mean_speed_along(0.0, 15.0, 25.0)) < 0.05);
  // Each step moves the body sideways by about 0.2 m (speed × step time).
  int steps = 0;
  for (const Footstep& f : r.footsteps) steps += f.time >= 15.0 ? 1 : 0;
  CHECK(std::abs(lateral) * 10.0 / steps == Approx(0.2).epsilon(0.25));
}

TEST_CASE("requested footsteps of 0.2 to 0.55 m land within a few cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 20.0);
  // 20 steps, one sine period of length, at the walk's own width.
  for (int k = 0; k < 20; ++k) s.footstep_plan.emplace_back(0.375 + 0.175 * std::sin(2.0 * M_PI * k / 20.0), 0.2);
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 20);
  INFO("median " << median(e) << " m, largest " << *std::max_element(e.begin(), e.end()) << " m");
  CHECK(median(e) < 0.03);
  CHECK(*std::max_element(e.begin(), e.end()) < 0.06);
}

TEST_CASE("requested footsteps at the walk's own step land within 1.5 cm", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 16.0);
  s.footstep_plan.assign(20, Eigen::Vector2d(0.385, 0.2));
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  const std::vector<double> e = footstep_misses(r);
  REQUIRE(e.size() == 20);
  CHECK(*std::max_element(e.begin(), e.end()) < 0.015);
}

TEST_CASE("a 180 degree turn on the spot", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 25.0);
  s.speed = 0.0;
  s.headings = {{12.0, M_PI}};
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(settle_time(r, 12.0, M_PI, 10.0 * M_PI / 180.0) <= 4.0);
  const WalkSample& before = *std::find_if(r.samples.begin(), r.samples.end(),
                                           [](const WalkSample& w) { return w.time >= 12.0; });
  CHECK((r.samples.back().p_WCom - before.p_WCom).head<2>().norm() < 0.5);  // on the spot
}

TEST_CASE("the seed's 4-state walk goes 120 s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 120.0);
  s.controller = parse_walk_controller(four_state_walk_controller_json(), "walk4.json", default_character());
  REQUIRE(s.controller->states.size() == 4);
  const ScenarioReport r = run_scenario(s, backends());
  CHECK_FALSE(r.fell);
  CHECK(r.distance > 80.0);
}

TEST_CASE("with the stable PD the seed's uniform 300/30 on every joint walks 120 s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  WalkControllerDef def = default_walk_controller(default_character());
  def.pd_mode = PdMode::kStable;
  for (JointGainsDef& g : def.joint_gains) g = JointGainsDef{{300.0, 30.0}, Eigen::Vector3d::Ones()};
  // The virtual torso PD is not a joint: it holds the 70 kg trunk and keeps 3000/300.
  Scenario s = walk(backend, 120.0);
  s.controller = def;
  const ScenarioReport r = run_scenario(s, backends());
  CHECK(r.warnings.empty());
  CHECK_FALSE(r.fell);
  CHECK(r.distance > 60.0);
}

TEST_CASE("the explicit PD warns about the seed's gains on the feet", "[scenario]") {
  WalkControllerDef def = default_walk_controller(default_character());
  for (JointGainsDef& g : def.joint_gains) g = JointGainsDef{{300.0, 30.0}, Eigen::Vector3d::Ones()};
  const WalkController c(default_character(), def, 1.0 / 2000.0);
  bool ankle = false, toe = false;
  for (const std::string& w : c.warnings()) {
    ankle |= w.find("Ankle") != std::string::npos;
    toe |= w.find("ToeJoint") != std::string::npos;
  }
  CHECK(ankle);
  CHECK(toe);
  // The default data is clean.
  CHECK(WalkController(default_character(), default_walk_controller(default_character()), 1.0 / 2000.0)
            .warnings()
            .empty());
}

namespace {

// Survives a 0.2 s torso push of `force` N at `angle` (heading frame = world
// here: the walk heads along +x) started at 4 evenly spaced phases of a stride.
void check_push_survival(const std::string& backend, double force, double angle) {
  const double stride = 0.906;  // two steps of this walk [s]
  for (int k = 0; k < 4; ++k) {
    const double start = 10.0 + k * stride / 4.0;
    INFO("backend " << backend << ", " << force << " N at " << angle * 180.0 / M_PI << " deg, phase " << k << "/4");
    Scenario s = walk(backend, start + 5.0);
    s.pushes = {{start, 0.2, force * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0)}};
    const ScenarioReport r = run_scenario(s, backends());
    CHECK_FALSE(r.fell);
  }
}

}  // namespace

TEST_CASE("pushes of 350 N at 45 degrees: no fall within 5 s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  for (const double deg : {45.0, 135.0, -45.0, -135.0}) check_push_survival(backend, 350.0, deg * M_PI / 180.0);
}

TEST_CASE("pushes of 300 N forward, backward, left and right: no fall within 5 s", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  for (const double deg : {0.0, 180.0, 90.0, -90.0}) check_push_survival(backend, 300.0, deg * M_PI / 180.0);
}

// The walk of the push studies' fourth stage, shipped as data
// (libsoccerbiped/docs/optimisation.md): at 380 N, above the default walk's
// weakest push on either engine (356 N forward on ODE, 319 N to the sides on
// Bullet), it keeps its feet forward and to both sides at every phase, and
// the default walk does not.
namespace {

WalkControllerDef push_optimised_walk() {
  return load_walk_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/walk_push.json", default_character());
}

}  // namespace

TEST_CASE("the push-optimised walk keeps its feet at 380 N forward and sideways — the default does not",
          "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  const WalkControllerDef optimised = push_optimised_walk();
  const double stride = 0.906;  // two steps of the default walk [s]
  const double force = 380.0;   // [N]
  int default_falls = 0;
  for (const double deg : {0.0, 90.0, -90.0})
    for (int k = 0; k < 4; ++k) {
      const double start = 10.0 + k * stride / 4.0, angle = deg * M_PI / 180.0;
      INFO("backend " << backend << ", " << force << " N at " << deg << " deg, phase " << k << "/4");
      Scenario s = walk(backend, start + 5.0);
      s.pushes = {{start, 0.2, force * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0)}};
      default_falls += run_scenario(s, backends()).fell ? 1 : 0;
      s.controller = optimised;
      CHECK_FALSE(run_scenario(s, backends()).fell);
    }
  CHECK(default_falls > 0);
}

TEST_CASE("the push-optimised walk meets 0.5, 1.0 and 1.3 m/s within 5 percent", "[scenario]") {
  // The push study's bar: its pushes were searched at 0.9 m/s, the slow
  // walk's schedule in a stage of its own.
  const std::string backend = GENERATE(from_range(backend_names()));
  const double speed = GENERATE(0.5, 1.0, 1.3);
  INFO("backend " << backend << ", speed " << speed);
  Scenario s = walk(backend, 60.0);
  s.controller = push_optimised_walk();
  s.speed = speed;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE_FALSE(r.fell);
  CHECK(r.mean_speed_along(0.0, 40.0, 60.0) == Approx(speed).epsilon(0.05));
}

TEST_CASE("a push that blows the engine up is an error naming the body and time, not a fall", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 2.0);
  s.pushes = {{1.0, 0.2, Eigen::Vector3d(1e15, 0, 0)}};
  try {
    run_scenario(s, backends());
    FAIL("a 1e15 N push ran to an outcome");
  } catch (const DataError& e) {
    CHECK(e.source() == "simulation");
    CHECK_THAT(e.path(), Catch::Matchers::StartsWith("t = 1.0"));
    CHECK_THAT(e.reason(), Catch::Matchers::StartsWith("the physics blew up: "));
  }
  // Asked not to throw, the run ends at the blow-up and the report says so.
  s.blow_up_is_error = false;
  const ScenarioReport blown = run_scenario(s, backends());
  REQUIRE(blown.simulation_error);
  CHECK_THAT(*blown.simulation_error, Catch::Matchers::StartsWith("simulation: t = 1.0"));
  CHECK_FALSE(blown.success);
  CHECK_FALSE(blown.fell);
  CHECK(blown.sim_time < 1.5);
  // Its end point is the last sane sample (the pelvis was thrown km away), walked at a walking speed.
  CHECK(blown.distance < 2.0);
  CHECK(blown.mean_speed < 2.0);
  CHECK_THAT(report_to_json(blown), Catch::Matchers::Contains("\"simulation_error\": \"simulation: t = 1.0"));
  // A hard but physical push is still a fall.
  s.blow_up_is_error = true;
  s.pushes = {{1.0, 0.2, Eigen::Vector3d(3000, 0, 0)}};
  const ScenarioReport r = run_scenario(s, backends());
  CHECK(r.fell);
}

TEST_CASE("a walk run is deterministic", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = walk(backend, 6.0);
  s.pushes = {{3.0, 0.2, Eigen::Vector3d(100, 80, 0)}};
  const ScenarioReport a = run_scenario(s, backends());
  const ScenarioReport b = run_scenario(s, backends());
  REQUIRE(a.samples.size() == b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) CHECK(a.samples[i].p_WCom == b.samples[i].p_WCom);
  CHECK(a.footsteps.size() == b.footsteps.size());
}

TEST_CASE("FEL with every PD gain halved walks 120 s and tracks within 10 percent of full gains", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  // 120 s of learning, then the error over the next 60 s against the
  // full-gain walk without FEL over the same window.
  Scenario full = walk(backend, 180.0);
  full.tracking_window_start = 120.0;
  Scenario half = full;
  half.gain_scale = 0.5;
  half.fel = true;
  Scenario half_plain = half;
  half_plain.fel = false;
  const ScenarioReport r_full = run_scenario(full, backends());
  const ScenarioReport r_half = run_scenario(half, backends());
  const ScenarioReport r_plain = run_scenario(half_plain, backends());
  INFO("RMS full " << r_full.tracking_error_rms << ", half+FEL " << r_half.tracking_error_rms << ", half "
                   << r_plain.tracking_error_rms);
  REQUIRE_FALSE(r_full.fell);
  REQUIRE_FALSE(r_half.fell);
  CHECK(r_half.tracking_error_rms <= 1.10 * r_full.tracking_error_rms);
  // The learning is what closes the gap: halved gains alone track worse, or
  // fall before the window (MuJoCo, at 58 s).
  CHECK((r_plain.fell || r_half.tracking_error_rms < r_plain.tracking_error_rms));
  // The spine is the one joint too soft for its load at half gains.
  REQUIRE(r_half.warnings.size() == 1);
  CHECK(r_half.warnings[0].find("FEL off on joint pelvis_torso") != std::string::npos);
}

TEST_CASE("FEL skips a joint whose servo barely holds its load up", "[scenario]") {
  WalkControllerDef def = default_walk_controller(default_character());
  def.fel.enabled = true;
  const WalkController stiff(default_character(), def, 1.0 / 2000.0);
  for (JointGainsDef& g : def.joint_gains) g.gains.kp *= 0.5;
  const WalkController soft(default_character(), def, 1.0 / 2000.0);
  def.fel.min_gravity_ratio = 0.0;
  const WalkController unchecked(default_character(), def, 1.0 / 2000.0);
  // Spine: 300 N·m/rad (default) and 150 against the 51 kg upper body's ~143 N·m/rad.
  auto warns_spine = [](const WalkController& c) {
    return std::any_of(c.warnings().begin(), c.warnings().end(),
                       [](const std::string& w) { return w.find("pelvis_torso") != std::string::npos; });
  };
  CHECK(warns_spine(soft));
  CHECK(warns_spine(stiff));  // 300 < 2.5 × 143 as well
  CHECK_FALSE(warns_spine(unchecked));
  def.fel.min_gravity_ratio = 2.0;
  for (JointGainsDef& g : def.joint_gains) g.gains.kp *= 2.0;
  CHECK_FALSE(warns_spine(WalkController(default_character(), def, 1.0 / 2000.0)));  // 300 ≥ 2 × 143
}

TEST_CASE("FEL learns nothing while the walk turns", "[scenario]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  // Updates 5–6 s (straight) and 7–8.5 s (turning to a heading π away at
  // 1 rad/s: the error stays above 0.2 rad until about 9 s).
  auto updates = [&](double max_heading_error) {
    Scenario s = walk(backend, 9.0);
    WalkControllerDef def = default_walk_controller(default_character());
    def.fel.enabled = true;
    def.fel.max_heading_error = max_heading_error;
    s.controller = def;
    s.headings.push_back({6.0, M_PI});
    ScenarioRun run(s, backends());
    std::array<long, 4> at{};
    const std::array<double, 4> times{5.0, 6.0, 7.0, 8.5};
    std::size_t next = 0;
    while (!run.finished()) {
      run.step();
      if (next < times.size() && run.time() >= times[next]) at[next++] = run.walk_memory().fel.learner.updates();
    }
    REQUIRE_FALSE(run.report().fell);
    return std::make_pair(at[1] - at[0], at[3] - at[2]);
  };
  const auto gated = updates(0.2), ungated = updates(M_PI);
  INFO("updates straight / turning: gated " << gated.first << " / " << gated.second << ", ungated " << ungated.first
                                            << " / " << ungated.second);
  CHECK(gated.first > 100);
  CHECK(gated.second == 0);
  CHECK(ungated.second > 100);
}
