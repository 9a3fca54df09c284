// Contract: gravity, the joint-torque API (frame, sign, magnitude) and joint
// limits behave the same on every backend.

#include <cmath>
#include <map>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "contract_backends.hpp"
#include "test_models.hpp"

using namespace soccerbiped;
using soccerbiped::contract::backend_names;
using soccerbiped::contract::backends;

namespace {

constexpr double kDt = 1.0 / 2000.0;

WorldConfig space_config() {  // no gravity, no ground
  WorldConfig c;
  c.gravity_W.setZero();
  c.ground = false;
  return c;
}

}  // namespace

TEST_CASE("a free body falls with g") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  WorldConfig config;
  config.ground = false;
  auto world = backends().create(backend, config);
  const CharacterModel box = soccerbiped::testing::single_body_model();
  const CharacterId id = world->add_character(box, box.default_pose);
  BallState ball0;
  ball0.p_WBl = Eigen::Vector3d(3, 0, 5);
  const BallId ball = world->add_ball(BallParams{}, ball0);
  const int steps = 2000;  // 1 s
  for (int i = 0; i < steps; ++i) world->step(kDt);
  CharacterState s;
  world->read_character_state(id, &s);
  const double t = steps * kDt;
  CHECK(world->time() == Approx(t));
  CHECK(world->steps() == steps);
  CHECK(s.bodies[0].v_WB.z() / t == Approx(-9.8).epsilon(0.005));
  CHECK(s.bodies[0].p_WB.z() - 5.0 == Approx(-0.5 * 9.8 * t * t).epsilon(0.005));
  CHECK(world->ball_state(ball).v_WBl.z() / t == Approx(-9.8).epsilon(0.005));
}

TEST_CASE("a hinge torque gives the relative acceleration the inertias predict") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend, space_config());
  const CharacterModel model = soccerbiped::testing::two_body_hinge_model();
  const CharacterId id = world->add_character(model, model.default_pose);
  const double tau = 0.5;  // [N·m] about +y
  const int steps = 200;
  const Eigen::Vector3d torque(0, tau, 0);
  for (int i = 0; i < steps; ++i) {
    world->add_joint_torques(id, &torque, 1);
    world->step(kDt);
  }
  CharacterState s;
  world->read_character_state(id, &s);
  // Anchor at both COMs: each body spins about its own COM; α_rel = τ (1/I_a + 1/I_b).
  const double i_a = model.bodies[0].inertia_B.y();
  const double i_b = model.bodies[1].inertia_B.y();
  const double alpha_expected = tau * (1.0 / i_a + 1.0 / i_b);
  const double alpha_measured = s.joints[0].w_PC_P.y() / (steps * kDt);
  CHECK(alpha_measured == Approx(alpha_expected).epsilon(0.02));
  // The child turns positively about the axis, the parent negatively.
  CHECK(s.bodies[1].w_WB.y() > 0);
  CHECK(s.bodies[0].w_WB.y() < 0);
  CHECK(s.bodies[1].w_WB.y() == Approx(tau / i_b * steps * kDt).epsilon(0.02));
}

TEST_CASE("a positive torque about each documented joint axis turns the child positively") {
  const CharacterModel& model = default_character();
  const CharacterPose pose = soccerbiped::testing::mid_range_pose(model);
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointDef& joint = model.joints[j];
    for (int k = 0; k < joint.dof(); ++k) {
      // The axis in the parent frame at this pose: the universal's second axis
      // is carried by the first rotation.
      Eigen::Vector3d axis_P = joint.axes[k];
      if (joint.type == JointType::kUniversal && k == 1)
        axis_P = Eigen::AngleAxisd(pose.joint_coordinates[j].x(), joint.axes[0]) * axis_P;
      std::map<std::string, Eigen::Vector3d> deltas;
      for (const std::string& backend : backend_names()) {
        INFO("backend " << backend << ", joint " << joint.name << ", axis " << k);
        auto world = backends().create(backend, space_config());
        const CharacterId id = world->add_character(model, pose);
        CharacterState s;
        world->read_character_state(id, &s);
        const Eigen::Vector3d angles0 = joint_angles(joint, s.joints[j].q_PC);
        std::vector<Eigen::Vector3d> tau(model.joints.size(), Eigen::Vector3d::Zero());
        for (int i = 0; i < 20; ++i) {
          tau[j] = s.bodies[joint.parent].q_WB * axis_P;  // 1 N·m, W
          world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
          world->step(kDt);
          world->read_character_state(id, &s);
        }
        const Eigen::Vector3d delta = joint_angles(joint, s.joints[j].q_PC) - angles0;
        CHECK(delta[k] > 0);
        CHECK(s.joints[j].w_PC_P.dot(axis_P) > 0);
        deltas[backend] = delta;
      }
      // Off-axis motion is real (bent limbs couple the axes), but every engine
      // must produce the same motion: that pins frame and sign together.
      for (const auto& [a, da] : deltas)
        for (const auto& [b, db] : deltas) {
          INFO(joint.name << " axis " << k << ": " << a << " vs " << b);
          CHECK((da - db).norm() <= 0.02 * da.norm());
        }
    }
  }
}

TEST_CASE("a large torque does not push the knee past its limits") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  const CharacterModel& model = default_character();
  const int knee = model.joint_index("lKnee");
  const JointDef& joint = model.joints[knee];
  struct Case { double start; double torque; };
  // Straight knee forced backward; bent knee forced further into flexion.
  for (const Case c : {Case{0.0, -500.0}, Case{2.3, 500.0}}) {
    INFO("start " << c.start << " rad, torque " << c.torque << " N·m");
    auto world = backends().create(backend, space_config());
    CharacterPose pose = model.zero_pose();
    pose.joint_coordinates[knee].x() = c.start;
    const CharacterId id = world->add_character(model, pose);
    std::vector<Eigen::Vector3d> tau(model.joints.size(), Eigen::Vector3d::Zero());
    CharacterState s;
    double lowest = 1e9, highest = -1e9;
    for (int i = 0; i < 1000; ++i) {  // 0.5 s
      world->read_character_state(id, &s);
      const double angle = joint_angles(joint, s.joints[knee].q_PC).x();
      lowest = std::min(lowest, angle);
      highest = std::max(highest, angle);
      tau[knee] = s.bodies[joint.parent].q_WB * (c.torque * joint.axes[0]);
      world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
      world->step(kDt);
    }
    CHECK(lowest >= joint.lower[0] - 0.05);
    CHECK(highest <= joint.upper[0] + 0.05);
    // And the torque really drove the knee to the stop it pushes against.
    if (c.torque < 0) CHECK(lowest < joint.lower[0] + 0.01);
    else CHECK(highest > joint.upper[0] - 0.01);
  }
}

TEST_CASE("large torques do not push the waist, neck or hips past their limits") {
  // Exact on backends that say so (World::exact_ball_joint_limits), approximate otherwise.
  // Shoulders are left out: their swing-2 limit (1.5 rad) sits next to the
  // Euler decomposition's singularity at π/2.
  const std::string backend = GENERATE(from_range(backend_names()));
  const CharacterModel& model = default_character();
  for (const char* name : {"pelvis_torso", "torso_head", "lHip", "rHip"}) {
    const int j = model.joint_index(name);
    const JointDef& joint = model.joints[j];
    for (int k = 0; k < 3; ++k) {
      for (const double sign : {-1.0, 1.0}) {
        INFO("backend " << backend << ", " << name << " axis " << k << ", torque sign " << sign);
        auto world = backends().create(backend, space_config());
        const CharacterId id = world->add_character(model, model.zero_pose());
        std::vector<Eigen::Vector3d> tau(model.joints.size(), Eigen::Vector3d::Zero());
        CharacterState s;
        world->read_character_state(id, &s);
        double lowest = 1e9, highest = -1e9;
        for (int i = 0; i < 1000; ++i) {  // 0.5 s of 150 N·m
          tau[j] = s.bodies[joint.parent].q_WB * (sign * 150.0 * joint.axes[k]);
          world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
          world->step(kDt);
          world->read_character_state(id, &s);
          const double angle = joint_angles(joint, s.joints[j].q_PC)[k];
          lowest = std::min(lowest, angle);
          highest = std::max(highest, angle);
        }
        if (world->exact_ball_joint_limits()) {
          CHECK(lowest >= joint.lower[k] - 0.05);
          CHECK(highest <= joint.upper[k] + 0.05);
        } else {
          // Approximate limits (documented by the backend): the stop engages
          // (the joint does not spin on under 0.5 s of 150 N·m) near the bound.
          CHECK(lowest >= joint.lower[k] - 0.9);
          CHECK(highest <= joint.upper[k] + 0.9);
        }
        // It did push against a stop: the joint moved well away from zero.
        CHECK(std::max(std::abs(lowest), std::abs(highest)) > 0.2);
      }
    }
  }
}

TEST_CASE("a force at a point of a body pushes its COM and turns it about the COM by r x F") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto world = backends().create(backend, space_config());
  const CharacterModel box = soccerbiped::testing::single_body_model();  // 2 kg, I = (0.02, 0.03, 0.04) kg·m²
  const CharacterId id = world->add_character(box, box.default_pose);
  CharacterState s;
  world->read_character_state(id, &s);
  // 4 N up, 0.1 m ahead of the COM (+x): r × F = (0, −0.4, 0) N·m.
  const Eigen::Vector3d f_W(0.0, 0.0, 4.0);
  const Eigen::Vector3d p_W = s.bodies[0].p_WB + Eigen::Vector3d(0.1, 0.0, 0.0);
  const int steps = 20;  // 0.01 s: the body turns by little, so r stays put
  for (int i = 0; i < steps; ++i) {
    world->add_body_force_at(id, 0, f_W, p_W);
    world->step(kDt);
  }
  world->read_character_state(id, &s);
  const double t = steps * kDt;
  CHECK(s.bodies[0].v_WB.z() == Approx(4.0 / 2.0 * t).epsilon(0.01));
  CHECK(s.bodies[0].w_WB.y() == Approx(-0.4 / 0.03 * t).epsilon(0.02));
  CHECK(std::abs(s.bodies[0].w_WB.x()) < 1e-6);
  CHECK(std::abs(s.bodies[0].w_WB.z()) < 1e-6);
}

namespace soccerbiped::contract::anchors {
int torque() { return 1; }
}  // namespace soccerbiped::contract::anchors
