// Feedback error learning on a small analytic plant: a 1-DOF pendulum whose
// PD servo follows a periodic target. Learning must move the torque from the
// feedback into the feed-forward table.

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "soccerbiped/control/ball_impact.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/control/fel_channels.hpp"
#include "soccerbiped/control/feedback_error_learning.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"

using namespace soccerbiped;

namespace {

struct CycleStats {
  double fb_rms = 0.0;     // feedback torque RMS over the cycle [N·m]
  double total_rms = 0.0;  // applied torque RMS [N·m]
  double error_rms = 0.0;  // tracking error RMS [rad]
};

// Pendulum I·θ̈ = τ − m·g·l·sin θ − b·θ̇, target θ_d(φ) = 0.5·sin(2πφ), period 1 s.
class Pendulum {
 public:
  explicit Pendulum(bool learn) : fel_(1, 100, 0.1) { fel_.set_learning(learn); }

  CycleStats cycle() {
    CycleStats s;
    const int n = 1000;
    const double dt = 1.0 / n, inertia = 0.5, mgl = 5.0, damping = 0.2, kp = 400.0, kd = 20.0;
    for (int i = 0; i < n; ++i) {
      const double phase = static_cast<double>(i) / n;
      const double target = 0.5 * std::sin(2 * M_PI * phase);
      const double target_rate = 0.5 * 2 * M_PI * std::cos(2 * M_PI * phase);
      const double fb = kp * (target - theta_) + kd * (target_rate - omega_);
      const double ff = fel_.feedforward(0, phase).x();
      fel_.observe(0, phase, Eigen::Vector3d(fb, 0, 0));
      const double tau = fb + ff;
      omega_ += dt * (tau - mgl * std::sin(theta_) - damping * omega_) / inertia;
      theta_ += dt * omega_;
      s.fb_rms += fb * fb;
      s.total_rms += tau * tau;
      s.error_rms += (target - theta_) * (target - theta_);
    }
    fel_.flush();
    s.fb_rms = std::sqrt(s.fb_rms / n);
    s.total_rms = std::sqrt(s.total_rms / n);
    s.error_rms = std::sqrt(s.error_rms / n);
    return s;
  }
  FeedbackErrorLearner& fel() { return fel_; }

 private:
  FeedbackErrorLearner fel_;
  double theta_ = 0.0, omega_ = 0.0;
};

// A servo held at θ = 0 is struck: the contact pushes with f(t) = J·g(t), a
// half-sine pulse of unit area over 20 ms, for impulses J of different size.
// The impact learner sees what the walk controller sees: the contact force of
// the last step, through a BallImpactTracker.
class StruckServo {
 public:
  // `per_impulse`: learn and play back per N·s of impulse (the ball-aware
  // scheme); otherwise the table is learned and played back as it is.
  explicit StruckServo(bool per_impulse, bool learn) : fel_(1, 100, 0.1), per_impulse_(per_impulse) {
    fel_.set_learning(learn);
  }

  // One impact of impulse J and the 0.4 s after it; returns the RMS feedback
  // torque over the impact window [N·m].
  double strike(double impulse) {
    const double dt = 1.0 / 2000.0, inertia = 0.5, kp = 200.0, kd = 20.0, contact = 0.02;
    double fb_sq = 0.0, f_last = 0.0;
    int n = 0;
    for (int i = 0; i < 800; ++i) {
      const double t = i * dt;
      tracker_.update(f_last > 0.0, Eigen::Vector3d(f_last, 0, 0), dt);
      const double fb = -kp * theta_ - kd * omega_;
      double ff = 0.0;
      if (tracker_.active()) {
        const double scale = per_impulse_ ? tracker_.impulse() : 1.0;
        ff = scale * fel_.feedforward(0, tracker_.phase()).x();
        fel_.observe(0, tracker_.phase(), Eigen::Vector3d(fb / scale, 0, 0));
        fb_sq += fb * fb;
        ++n;
      }
      const double f = t < contact ? impulse * M_PI / (2 * contact) * std::sin(M_PI * t / contact) : 0.0;
      omega_ += dt * (fb + ff + f) / inertia;
      theta_ += dt * omega_;
      f_last = f;
    }
    fel_.flush();
    return std::sqrt(fb_sq / std::max(n, 1));
  }

 private:
  FeedbackErrorLearner fel_;
  BallImpactTracker tracker_{0.3, 0.1};
  bool per_impulse_;
  double theta_ = 0.0, omega_ = 0.0;
};

}  // namespace

TEST_CASE("FEL: after 60 cycles the feedback share of the torque is below 10 percent") {
  Pendulum learned(true), plain(false);
  CycleStats first{}, last{}, reference{};
  for (int k = 0; k < 60; ++k) {
    const CycleStats s = learned.cycle();
    if (k == 2) first = s;  // after the start-up transient
    last = s;
    reference = plain.cycle();
  }
  INFO("feedback share: cycle 3 " << first.fb_rms / first.total_rms << ", cycle 60 " << last.fb_rms / last.total_rms);
  CHECK(first.fb_rms / first.total_rms > 0.3);  // without learning the PD does the work
  CHECK(last.fb_rms / last.total_rms < 0.10);
  // Tracking is better than the same PD without learning.
  CHECK(last.error_rms < 0.2 * reference.error_rms);
}

TEST_CASE("FEL: the update is tau_ff <- (1-a) tau_ff + a (tau_ff + tau_fb), once per bin visit") {
  FeedbackErrorLearner fel(2, 20, 0.1);
  // Three ticks in bin 0 with feedback 1, 2, 3: one update with their mean.
  for (double fb : {1.0, 2.0, 3.0}) fel.observe(0, 0.01, Eigen::Vector3d(fb, 0, -fb));
  CHECK(fel.feedforward(0, 0.01).isZero());  // not applied until the bin is left
  fel.observe(0, 0.06, Eigen::Vector3d::Zero());  // bin 1
  CHECK(fel.feedforward(0, 0.01).isApprox(Eigen::Vector3d(0.2, 0, -0.2)));
  CHECK(fel.feedforward(1, 0.01).isZero());  // other channels untouched
  // Second visit: (1 − 0.1)·0.2 + 0.1·(0.2 + 4) = 0.6.
  fel.observe(0, 0.02, Eigen::Vector3d(4, 0, 0));
  fel.flush();
  CHECK(fel.feedforward(0, 0.02).x() == Approx(0.6));
}

TEST_CASE("FEL tables save and load, and shapes are checked") {
  FeedbackErrorLearner a(3, 50, 0.1);
  a.observe(2, 0.5, Eigen::Vector3d(1, 2, 3));
  a.flush();
  FeedbackErrorLearner b(3, 50, 0.1);
  b.load_json(a.to_json(), "fel.json");
  CHECK(b.feedforward(2, 0.5).isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  FeedbackErrorLearner c(3, 40, 0.1);
  CHECK_THROWS_WITH(c.load_json(a.to_json(), "fel.json"), Catch::Matchers::Contains("3 channels × 50 bins"));
  std::string extra = a.to_json();
  extra.insert(1, "\"phase_bins\": 50, ");
  CHECK_THROWS_WITH(b.load_json(extra, "fel.json"), Catch::Matchers::StartsWith("fel.json: /phase_bins: unknown field"));
  CHECK_THROWS_AS(FeedbackErrorLearner(1, 10, 0.1), DataError);
  CHECK_THROWS_AS(FeedbackErrorLearner(1, 2000, 0.1), DataError);
}

TEST_CASE("the controller file's FEL stiffness margin is read and checked") {
  std::string text = default_walk_controller_json();
  const std::string key = "\"min_gravity_ratio\": 2.5";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  CHECK(parse_walk_controller(text, "walk.json", default_character()).fel.min_gravity_ratio == 2.5);
  text.replace(at, key.size(), "\"min_gravity_ratio\": 1.5");
  CHECK(parse_walk_controller(text, "walk.json", default_character()).fel.min_gravity_ratio == 1.5);
  text.replace(at, key.size(), "\"min_gravity_ratio\": -1.0");
  try {
    parse_walk_controller(text, "walk.json", default_character());
    FAIL("a negative margin was accepted");
  } catch (const DataError& e) {
    CHECK(std::string(e.what()).find("/fel/min_gravity_ratio") != std::string::npos);
  }
}

TEST_CASE("a walk controller file with a misspelt field is rejected at that field") {
  std::string text = default_walk_controller_json();
  const std::string key = "\"min_gravity_ratio\"";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  text.replace(at, key.size(), "\"min_gravity_ration\"");
  try {
    parse_walk_controller(text, "walk.json", default_character());
    FAIL("a misspelt field was accepted");
  } catch (const DataError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Matchers::StartsWith("walk.json: /fel/min_gravity_ration: unknown field"));
  }
}

TEST_CASE("the ball impact tracker times a contact from its start and integrates its impulse") {
  BallImpactTracker impact(0.3, 0.1);
  const double dt = 0.001;
  CHECK(impact.age() < 0.0);
  impact.update(false, Eigen::Vector3d(50, 0, 0), dt);  // a force without contact starts nothing
  CHECK(impact.age() < 0.0);
  CHECK_FALSE(impact.active());
  // 10 ms at 60 N forward and 80 N up: 0.6 and 0.8 N·s, |J| = 1 N·s.
  for (int i = 0; i < 10; ++i) impact.update(true, Eigen::Vector3d(60, 0, 80), dt);
  CHECK(impact.impulse() == Approx(1.0));
  CHECK(impact.age() == Approx(0.009));
  CHECK(impact.active());
  CHECK(impact.phase() == Approx(0.009 / 0.3));
  // After the contact the impulse holds; past the window it is no impact.
  for (int i = 0; i < 100; ++i) impact.update(false, Eigen::Vector3d::Zero(), dt);
  CHECK(impact.impulse() == Approx(1.0));
  CHECK(impact.active());
  for (int i = 0; i < 200; ++i) impact.update(false, Eigen::Vector3d::Zero(), dt);
  CHECK_FALSE(impact.active());
  // A new contact restarts the clock and the impulse; a graze is no impact.
  impact.update(true, Eigen::Vector3d(5, 0, 0), dt);
  CHECK(impact.age() == 0.0);
  CHECK(impact.impulse() == Approx(0.005));
  CHECK_FALSE(impact.active());
}

TEST_CASE("impact learning per unit impulse anticipates an impact harder than any it learned from") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> impulse(0.5, 2.0);
  StruckServo per_impulse(true, true), as_is(false, true), none(false, false);
  for (int k = 0; k < 200; ++k) {
    const double j = impulse(rng);
    per_impulse.strike(j);
    as_is.strike(j);
  }
  // A 3 N·s impact, outside the range learned from.
  const double fb_per_impulse = per_impulse.strike(3.0), fb_as_is = as_is.strike(3.0), fb_none = none.strike(3.0);
  INFO("RMS feedback over the window: per impulse " << fb_per_impulse << ", as is " << fb_as_is << ", none "
                                                    << fb_none);
  CHECK(fb_per_impulse < 0.25 * fb_none);
  // A table that ignores the impulse learns the mean impact and undershoots this one.
  CHECK(fb_per_impulse < 0.5 * fb_as_is);
}

TEST_CASE("the controller file's ball-aware FEL settings are read and checked") {
  std::string text = default_walk_controller_json();
  const std::string key = "\"min_gravity_ratio\": 2.5";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  const WalkControllerDef plain = parse_walk_controller(text, "walk.json", default_character());
  CHECK_FALSE(plain.fel.ball_aware);
  CHECK(plain.fel.max_heading_error == 0.2);
  std::string aware = text;
  aware.replace(at, key.size(), key + ", \"ball_aware\": true, \"impact_window\": 0.25, \"max_heading_error\": 0.1");
  const WalkControllerDef def = parse_walk_controller(aware, "walk.json", default_character());
  CHECK(def.fel.ball_aware);
  CHECK(def.fel.impact_window == 0.25);
  CHECK(def.fel.max_heading_error == 0.1);
  for (const char* bad : {"\"impact_window\": 0", "\"impact_window\": 3", "\"max_heading_error\": -0.1",
                          "\"max_heading_error\": 4"}) {
    std::string t = text;
    t.replace(at, key.size(), key + ", " + bad);
    INFO(bad);
    const std::string field = std::string(bad).substr(1, std::string(bad).find('"', 1) - 1);
    try {
      parse_walk_controller(t, "walk.json", default_character());
      FAIL("accepted");
    } catch (const DataError& e) {
      CHECK(std::string(e.what()).find("/fel/" + field) != std::string::npos);
    }
  }
}

TEST_CASE("ball-aware FEL adds tables for ball steps and impacts") {
  WalkControllerDef def = default_walk_controller(default_character());
  def.fel.enabled = true;
  const int per_state = static_cast<int>(default_character().joints.size()) + 1;  // joints and the root
  const int states = static_cast<int>(def.states.size());
  CHECK(WalkController(default_character(), def, 1.0 / 2000.0).initial_memory().fel.learner.channels() == states * per_state);
  def.fel.ball_aware = true;
  CHECK(WalkController(default_character(), def, 1.0 / 2000.0).initial_memory().fel.learner.channels() == 2 * states * per_state + per_state);
}

TEST_CASE("FEL learns the virtual torso's torque only with learn_torso, and the footstep walk's file keeps it off") {
  const CharacterModel& model = default_character();
  const LegJoints legs = find_leg_joints(model, "test");
  const int torso = static_cast<int>(model.joints.size());  // the virtual torso's channel index
  int arm = -1;  // a joint that learns in any stance: in neither leg
  for (int j = 0; j < torso && arm < 0; ++j)
    if (!legs.in_leg[0][j] && !legs.in_leg[1][j] && j != model.root) arm = j;
  REQUIRE(arm >= 0);
  const auto learned = [&](bool learn_torso, int joint) {
    WalkControllerDef def = default_walk_controller(model);
    def.fel.enabled = true;
    def.fel.min_gravity_ratio = 0.0;  // every joint may learn
    def.fel.learn_torso = learn_torso;
    const FelChannels channels(model, def, legs);
    FelMemory memory = channels.initial_memory();
    FelTick tick;
    tick.q_WC = Eigen::Quaterniond::Identity();
    tick.steady = true;
    // Feedback of 10 N·m about x at every phase, over a cycle and a half.
    for (int i = 0; i <= 150; ++i) {
      tick.phase = std::fmod(i / 100.0, 1.0);
      Eigen::Vector3d tau_W(10.0, 0.0, 0.0);
      channels.apply(joint, tick, memory, &tau_W);
    }
    return memory.learner.feedforward(channels.channel(joint, tick), 0.25).x();
  };
  CHECK(learned(true, torso) > 0.5);
  CHECK(learned(false, torso) == 0.0);
  CHECK(learned(false, arm) > 0.5);  // the other servos still learn

  CHECK(default_walk_controller(model).fel.learn_torso);
  const WalkControllerDef footstep =
      parse_walk_controller(capture_point_walk_controller_json(), "walk.json", human_feet_character());
  CHECK_FALSE(footstep.fel.learn_torso);
}
