// Scenario tests of the soccer skills on every backend: the real walk, the
// approach, the kick and the dribble, asserting outcomes (never wall time).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/report.hpp"
#include "test_backends.hpp"

using namespace soccerbiped;
using soccerbiped::testing::backend_names;
using soccerbiped::testing::backends;
using soccerbiped::testing::soccer_tuned;

namespace {

Scenario kick(const std::string& backend, Eigen::Vector2d ball, Eigen::Vector2d goal) {
  Scenario s;
  s.name = "kick";
  s.skill = ScenarioSkill::kKick;
  s.backend = backend;
  s.duration = 30.0;
  s.ball = BallRelease{ball, Eigen::Vector2d::Zero()};
  GoalDef g;
  g.center_W = goal;
  s.goal = g;
  return s;
}

Scenario dribble(const std::string& backend, Eigen::Vector2d ball, Eigen::Vector2d goal) {
  Scenario s = kick(backend, ball, goal);
  s.name = "dribble";
  s.skill = ScenarioSkill::kDribble;
  s.duration = 60.0;
  return s;
}

// The dribble planned in footsteps, on the footstep walk and the human-feet character.
Scenario footstep_dribble(const std::string& backend, Eigen::Vector2d ball, Eigen::Vector2d goal) {
  Scenario s = dribble(backend, ball, goal);
  s.character = human_feet_character();
  s.controller = capture_point_walk_controller(s.character);
  s.soccer = load_soccer_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/dribble_footstep.json");
  return s;
}

// The kick on placed feet, on the footstep walk and the human-feet character.
Scenario footstep_kick(const std::string& backend, Eigen::Vector2d ball, Eigen::Vector2d target, double distance) {
  Scenario s = kick(backend, ball, target);
  s.goal.reset();
  s.kick_target_W = target;
  s.kick_distance = distance;
  s.duration = 25.0;
  s.character = human_feet_character();
  s.controller = capture_point_walk_controller(s.character);
  s.soccer = load_soccer_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/kick_footstep.json");
  return s;
}

}  // namespace

TEST_CASE("the kick on placed feet sends the ball along the aim, as far as its law says on ODE and Bullet",
          "[scenario][soccer]") {
  // The stance foot placed beside the ball and a strike along the aim from
  // a wind-up: the ball leaves within 0.03 rad of the target's bearing on
  // every engine (ODE, Bullet: 0.007-0.017; the reshaped SIMBICON kick aims
  // by ±3 cm of contact offset). The law (kick_footstep.json) was measured on
  // ODE and Bullet, where the ball rests within 3% of the distance asked;
  // MuJoCo's ball rolls 20-37% farther for the same strike.
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const Eigen::Vector2d ball(3.0, 0.0), target(30.0, 3.0);
  const double bearing = std::atan2(target.y() - ball.y(), target.x() - ball.x());
  std::vector<double> rests;
  for (const double distance : {3.0, 6.0}) {
    INFO("distance " << distance);
    const ScenarioReport r = run_scenario(footstep_kick(backend, ball, target, distance), backends());
    CHECK_FALSE(r.fell);
    REQUIRE(r.kick);
    CHECK(r.kick->walking_after);
    CHECK(std::abs(r.kick->launch_direction - bearing) <= 0.03);
    CHECK(r.unplanned_contacts.empty());
    REQUIRE(r.kick->rest_distance);
    rests.push_back(*r.kick->rest_distance);
    if (backend != "mujoco") CHECK(*r.kick->rest_distance == Approx(distance).epsilon(0.1));
  }
  CHECK(rests[1] > rests[0] + 2.0);
}

TEST_CASE("the penalty kick: ball 3 m ahead, goal 11 m beyond it", "[scenario][soccer]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const ScenarioReport r = run_scenario(kick(backend, {3.0, 0.0}, {14.0, 0.0}), backends());
  CHECK_FALSE(r.fell);
  REQUIRE(r.kick);
  REQUIRE(r.goal);
  CHECK(r.goal->scored);
  CHECK(std::abs(*r.goal->lateral_miss) < 2.0);
  CHECK(r.kick->ball_speed > 6.0);
  CHECK(r.kick->foot_speed > 2.0);
  // Still walking 3 s after the kick: the run lasted that long, steps were taken, no fall.
  CHECK(r.kick->walking_after);
  CHECK(r.sim_time >= r.kick->contact_time.value() + 3.0 - 1e-9);
  CHECK(r.success);
}

TEST_CASE("kicks from varied starts score without a fall", "[scenario][soccer]") {
  // The first six starts of the kick family (ball 2–5 m away within ±60°,
  // goal 11 m beyond it within ±20° of the biped→ball line), seeded once.
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> starts = {
      {{4.935, -0.056}, {15.894, -1.007}}, {{2.710, 2.528}, {11.947, 8.500}}, {{3.832, -0.952}, {13.843, -5.510}},
      {{2.389, -2.062}, {9.853, -10.142}}, {{2.009, 2.252}, {9.192, 10.583}}, {{3.451, -1.986}, {12.829, -7.735}}};
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  int scored = 0;
  for (const auto& [ball, goal] : starts) {
    const ScenarioReport r = run_scenario(kick(backend, ball, goal), backends());
    INFO("ball " << ball.transpose() << " goal " << goal.transpose());
    CHECK_FALSE(r.fell);
    scored += r.success ? 1 : 0;
  }
  // The bar is 90%: on this subset, every one.
  CHECK(scored == static_cast<int>(starts.size()));
}

TEST_CASE("long kicks: the goal 20 m beyond the ball, ball faster than 8 m/s", "[scenario][soccer]") {
  // Trials 0–3 of the eval family kick-long (seed 1).
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> starts = {
      {{3.335, -2.303}, {20.990, -11.699}}, {{2.303, -3.565}, {13.081, -20.413}},
      {{1.501, -1.596}, {14.067, -17.155}}, {{1.760, -2.252}, {13.392, -18.522}}};
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  std::vector<double> speeds;
  for (const auto& [ball, goal] : starts) {
    const ScenarioReport r = run_scenario(kick(backend, ball, goal), backends());
    INFO("ball " << ball.transpose() << " goal " << goal.transpose());
    CHECK_FALSE(r.fell);
    CHECK(r.success);
    REQUIRE(r.kick);
    speeds.push_back(r.kick->ball_speed);
  }
  std::sort(speeds.begin(), speeds.end());
  CHECK(0.5 * (speeds[1] + speeds[2]) >= 8.0);  // the median
}

TEST_CASE("aimed kicks into a 2 m wide goal at 11 m", "[scenario][soccer]") {
  // Trials 0–9 of the eval family kick-aim (seed 1).
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> starts = {
      {{2.353, -1.590}, {10.197, -9.302}}, {{2.017, -2.067}, {10.329, -9.272}}, {{3.092, 0.788}, {13.960, 2.484}},
      {{3.082, -3.046}, {9.680, -11.847}}, {{3.056, 2.387}, {13.296, 6.404}},   {{3.048, -2.044}, {12.412, -7.816}},
      {{3.052, -1.390}, {13.205, -5.621}}, {{2.185, -1.205}, {12.786, -4.140}}, {{3.723, 1.038}, {14.723, 0.988}},
      {{3.355, 0.302}, {14.316, 1.223}}};
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  int hits = 0;
  std::vector<double> misses;  // |lateral miss| at the goal line; a ball that never gets there counts as far off
  for (const auto& [ball, goal] : starts) {
    Scenario s = kick(backend, ball, goal);
    s.goal->width = 2.0;
    const ScenarioReport r = run_scenario(s, backends());
    INFO("ball " << ball.transpose() << " goal " << goal.transpose());
    CHECK_FALSE(r.fell);
    hits += r.success ? 1 : 0;
    misses.push_back(r.goal && r.goal->lateral_miss ? std::abs(*r.goal->lateral_miss) : 1e9);
  }
  std::sort(misses.begin(), misses.end());
  for (const double m : misses) UNSCOPED_INFO("miss " << m);
  CHECK(hits >= 7);
  CHECK(0.5 * (misses[4] + misses[5]) <= 0.5);  // the target for the median miss
}

TEST_CASE("the quick-kick approach scores within 10 s where the default walks round the ball", "[scenario][soccer]") {
  // Three held-out starts of the quick-kick study (seeds 502 and 503, as drawn: the
  // loop depends on where the walker meets the line, and rounded starts can
  // meet it elsewhere) where kick.json's approach reaches the ball off the line,
  // goes back behind it and loops (15–21 s to the goal on every engine):
  // kick_quick.json follows the line instead.
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> starts = {
      {{2.5505907788689504, -1.9220967896677172}, {12.953722904783106, -5.496287882876478}},
      {{1.2453475741358013, 1.8525967311858336}, {6.215141605632761, 11.665911527140215}},
      {{2.8048113683230684, 2.47653219129313}, {12.91987204254216, 6.7992104764383985}}};
  const SoccerControllerDef quick =
      load_soccer_controller_file(SOCCERBIPED_SOURCE_DATA_DIR "/controllers/kick_quick.json");
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  for (const auto& [ball, goal] : starts) {
    INFO("ball " << ball.transpose() << " goal " << goal.transpose());
    const ScenarioReport by_default = run_scenario(kick(backend, ball, goal), backends());
    Scenario s = kick(backend, ball, goal);
    s.soccer = quick;
    const ScenarioReport r = run_scenario(s, backends());
    CHECK_FALSE(r.fell);
    CHECK(r.success);
    REQUIRE(r.goal);
    REQUIRE(r.goal->time);
    CHECK(*r.goal->time <= 10.0);
    REQUIRE(by_default.goal);
    REQUIRE(by_default.goal->time);
    CHECK(*by_default.goal->time > *r.goal->time + 5.0);
  }
}

TEST_CASE("open-field kicks of 5, 10 and 15 m stop within 20% of the commanded distance", "[scenario][soccer]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  for (const double distance : {5.0, 10.0, 15.0}) {
    INFO("distance " << distance);
    Scenario s = kick(backend, {3.0, 0.0}, {30.0, 0.0});
    s.goal.reset();
    s.kick_target_W = Eigen::Vector2d(30.0, 0.0);
    s.kick_distance = distance;
    s.duration = 40.0;
    const ScenarioReport r = run_scenario(s, backends());
    CHECK_FALSE(r.fell);
    REQUIRE(r.kick);
    REQUIRE(r.kick->rest_distance);
    CHECK(*r.kick->rest_distance == Approx(distance).epsilon(0.2));
    CHECK(r.kick->walking_after);
  }
}

TEST_CASE("dribbles from varied starts score without a fall", "[scenario][soccer]") {
  // Trials 0–7 of the eval family dribble (--seed 1), exactly, with their run
  // seeds: ball 1–3 m away within ±90°, goal 15–25 m beyond it within ±30° of
  // the biped's facing.
  struct Start {
    Eigen::Vector2d ball, goal;
    std::uint32_t seed;
  };
  const std::vector<Start> starts = {
      {{1.4505723419985408, -0.6848126757708898}, {24.1051658939068, -6.264182721220833}, 2701753470u},
      {{0.9715692138052718, -2.010903535755044}, {16.46888619456514, 6.305708836335551}, 2941674639u},
      {{2.1330066320575343, -1.277281348450721}, {17.276401780429627, -0.12133916972878178}, 3685619865u},
      {{1.0137914892219064, -0.4117862287882908}, {21.2123880948233, 4.296345107091954}, 2182214513u},
      {{0.6477740982086427, -2.6969425813833796}, {18.211043833349567, -2.0407419767821087}, 3650098656u},
      {{0.950428262885266, -0.8489261441345013}, {18.839196280706112, 6.20006801937195}, 2100294601u},
      {{0.0473113795945604, 2.459679624825359}, {22.45408768200151, 13.087228772421636}, 3539894192u},
      {{0.505607594133476, -1.163674383404826}, {16.07085390163745, 0.06527697937636656}, 3268168082u}};
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  int scored = 0, falls = 0;
  for (const Start& start : starts) {
    Scenario sc = dribble(backend, start.ball, start.goal);
    sc.seed = start.seed;
    const ScenarioReport r = run_scenario(sc, backends());
    falls += r.fell ? 1 : 0;
    scored += r.success ? 1 : 0;
  }
  // The eval scores 8 (ODE) and 6 (Bullet) of these, without a fall; over its
  // 50 starts the dribble scores 94% (ODE, no fall) and 86% (Bullet, two
  // falls). The bar is 90% without a fall.
  CHECK(scored >= 6);
  CHECK(falls == 0);
}

TEST_CASE("the default dribble: ball 1.5 m ahead, goal 20 m beyond it", "[scenario][soccer]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const ScenarioReport r = run_scenario(dribble(backend, {1.5, 0.0}, {21.5, 0.0}), backends());
  CHECK_FALSE(r.fell);
  REQUIRE(r.goal);
  CHECK(r.goal->scored);
  REQUIRE(r.ball);
  CHECK(r.ball->touches >= 3);  // dribbled, not kicked once
  REQUIRE(r.ball->first_touch_time);
  CHECK(r.ball->max_distance_from_com < 3.0);
  CHECK(r.success);
  // Every tap is logged with its launch: after the first touch, in order,
  // each sending the ball off faster than it rolled, never faster than the
  // ball ever went, and forward (within 60 degrees of the goal line, +x).
  REQUIRE(r.tap_launches.size() >= 3);
  CHECK(static_cast<int>(r.tap_launches.size()) <= r.taps);
  CHECK(r.tap_launches.front().contact_time.value() >= *r.ball->first_touch_time - 1e-9);
  for (std::size_t i = 0; i < r.tap_launches.size(); ++i) {
    const KickRecord& t = r.tap_launches[i];
    REQUIRE(t.contact_time);
    INFO("tap " << i << " at " << *t.contact_time << " s");
    if (i > 0) CHECK(*t.contact_time > *r.tap_launches[i - 1].contact_time);
    CHECK(t.ball_speed > 0.5);
    CHECK(t.ball_speed <= r.ball->max_speed + 1e-9);
    CHECK(std::abs(t.launch_direction) < 1.05);
    CHECK(t.strength == Approx(default_dribble_controller().dribble.tap_strength));
  }

  // With a finishing shot from 8 m the last touch is a kick: the ball is
  // struck harder than any tap and the goal comes sooner. (On MuJoCo the shot
  // left at 4.9–5.1 m/s against taps of up to 3.9 m/s: reported, not asserted.)
  if (!soccer_tuned(backend)) return;
  Scenario shoot = dribble(backend, {1.5, 0.0}, {21.5, 0.0});
  shoot.soccer = default_dribble_controller();
  shoot.soccer->dribble.finish_distance = 8.0;
  const ScenarioReport f = run_scenario(shoot, backends());
  CHECK_FALSE(f.fell);
  REQUIRE(f.goal);
  CHECK(f.goal->scored);
  REQUIRE(f.ball);
  CHECK(f.ball->touches >= 3);
  CHECK(f.ball->max_speed > r.ball->max_speed + 1.5);
  REQUIRE(f.goal->time);
  REQUIRE(r.goal->time);
  CHECK(*f.goal->time < *r.goal->time - 2.0);
}

TEST_CASE("a soccer run is deterministic", "[scenario][soccer]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = kick(backend, {3.0, 0.5}, {14.0, 1.0});
  s.duration = 6.0;
  const ScenarioReport a = run_scenario(s, backends());
  const ScenarioReport b = run_scenario(s, backends());
  REQUIRE(a.ball);
  REQUIRE(b.ball);
  CHECK(a.ball->end == b.ball->end);
  CHECK(a.biped_end == b.biped_end);
  CHECK(a.ball->touches == b.ball->touches);
}

TEST_CASE("ball-aware FEL learns ball steps and impacts apart and leaves a walk without a ball as it was",
          "[scenario][soccer]") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const CharacterModel& model = default_character();
  WalkControllerDef def = default_walk_controller(model);
  def.fel.enabled = true;
  const int per_context = static_cast<int>(def.states.size() * (model.joints.size() + 1));
  // Entries of channels [from, to) that are not zero.
  auto learned = [&](const FeedbackErrorLearner& fel, int from, int to) {
    int n = 0;
    for (int c = from; c < to; ++c)
      for (int b = 0; b < fel.bins(); ++b) n += !fel.feedforward(c, (b + 0.5) / fel.bins()).isZero();
    return n;
  };
  auto run_to_end = [&](Scenario s) {
    auto run = std::make_unique<ScenarioRun>(s, backends());
    while (!run->finished()) run->step();
    REQUIRE_FALSE(run->report().fell);
    return run;
  };

  // Without a ball: the plain tables come out exactly as without ball awareness.
  Scenario walk;
  walk.backend = backend;
  walk.duration = 10.0;
  walk.controller = def;
  const auto plain = run_to_end(walk);
  def.fel.ball_aware = true;
  walk.controller = def;
  const auto aware = run_to_end(walk);
  const FeedbackErrorLearner& p = plain->walk_memory().fel.learner;
  const FeedbackErrorLearner& a = aware->walk_memory().fel.learner;
  REQUIRE(a.channels() == 2 * per_context + per_context / static_cast<int>(def.states.size()));
  bool same = true;
  for (int c = 0; c < per_context; ++c)
    for (int b = 0; b < p.bins(); ++b)
      same &= p.feedforward(c, (b + 0.5) / p.bins()) == a.feedforward(c, (b + 0.5) / a.bins());
  CHECK(same);
  CHECK(learned(a, 0, per_context) > 100);
  CHECK(learned(a, per_context, a.channels()) == 0);

  // Dribbling: the tap steps and the impacts fill tables of their own.
  Scenario d = dribble(backend, {1.5, 0.0}, {21.5, 0.0});
  d.duration = 20.0;
  d.controller = def;
  const auto dribbling = run_to_end(d);
  const FeedbackErrorLearner& f = dribbling->walk_memory().fel.learner;
  REQUIRE(dribbling->task()->taps() > 0);
  INFO("ball-step entries " << learned(f, per_context, 2 * per_context) << ", impact entries "
                            << learned(f, 2 * per_context, f.channels()));
  CHECK(learned(f, per_context, 2 * per_context) > 100);
  CHECK(learned(f, 2 * per_context, f.channels()) > 50);
}

TEST_CASE("a ball met on the way, not by a planned touch, is reported as an unplanned contact", "[scenario][soccer]") {
  // The ball in the right foot's lane 0.6 m ahead: the footstep dribble's
  // entry steps are the walk's own (nothing is planned yet), and the first
  // right swing meets it at walking speed.
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  Scenario s = footstep_dribble(backend, {0.6, -0.1}, {20.6, 0.0});
  s.duration = 3.0;
  const ScenarioReport r = run_scenario(s, backends());
  REQUIRE(r.ball);
  REQUIRE(r.ball->first_touch_time);
  REQUIRE_FALSE(r.unplanned_contacts.empty());
  const BallContact& c = r.unplanned_contacts.front();
  // The ball's first touch (the runner's own record) is that contact.
  CHECK(c.time == Approx(*r.ball->first_touch_time).margin(1e-9));
  CHECK(c.time < 2.0);  // within the entry steps (two, ~0.5 s each)
  CHECK(c.leg == Side::kRight);
  CHECK(c.foot_speed > 1.0);  // an unshaped swing, not a soft touch
  CHECK((c.p_WBall.head<2>() - Eigen::Vector2d(0.6, -0.1)).norm() < 0.02);
  for (const KickRecord& t : r.tap_launches) CHECK(t.contact_time != c.time);
}

TEST_CASE("the footstep dribble plays the ball with soft touches and keeps it close where taps launch it hard",
          "[scenario][soccer]") {
  // The default dribble's start, a ball 1.5 m ahead and a goal 20 m beyond:
  // the footstep dribble (on the footstep walk) scores with touches shaped by
  // the swing-touch API; the walking-swing taps of the default dribble, in
  // the same start, launch the ball harder (medians 1.4-1.5 m/s on the three
  // engines against 2.3-3.3 m/s over 12 m).
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const ScenarioReport taps = run_scenario(dribble(backend, {1.5, 0.0}, {21.5, 0.0}), backends());
  Scenario s = footstep_dribble(backend, {1.5, 0.0}, {21.5, 0.0});
  s.duration = 60.0;
  const ScenarioReport r = run_scenario(s, backends());
  CHECK_FALSE(r.fell);
  REQUIRE(r.goal);
  CHECK(r.goal->scored);
  REQUIRE(r.ball);
  CHECK(r.ball->max_distance_from_com <= 1.4);
  REQUIRE(r.tap_launches.size() >= 5);
  // Every contact was a planned touch: the report counts none as unplanned.
  CHECK(r.unplanned_contacts.empty());
  // The dribbling touches (the last two are the shot, planned past the goal).
  std::vector<double> launches;
  for (std::size_t i = 0; i + 2 < r.tap_launches.size(); ++i) launches.push_back(r.tap_launches[i].ball_speed);
  for (double v : launches) UNSCOPED_INFO("launch " << v << " m/s");
  CHECK(*std::max_element(launches.begin(), launches.end()) <= 2.2);
  CHECK(*std::min_element(launches.begin(), launches.end()) >= 1.2);
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
  };
  std::vector<double> tapped;
  for (const KickRecord& t : taps.tap_launches) tapped.push_back(t.ball_speed);
  REQUIRE(tapped.size() >= 3);
  CHECK(median(tapped) > median(launches) + 0.3);
}
