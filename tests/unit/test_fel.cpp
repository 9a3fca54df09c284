// Feedback error learning on a small analytic plant: a 1-DOF pendulum whose
// PD servo follows a periodic target. Learning must move the torque from the
// feedback into the feed-forward table.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/data_error.hpp"
#include "soccerbiped/character_loader.hpp"
#include "soccerbiped/feedback_error_learning.hpp"
#include "soccerbiped/walk_controller_loader.hpp"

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
