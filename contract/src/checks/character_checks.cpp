// Contract: the character as built by every backend — mass, pose, snapshot
// consistency, standing ground reaction, friction sign and determinism.

#include <cmath>
#include <cstring>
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

// A character holding its default pose with PD, optionally pushed at the pelvis.
struct StandingRun {
  std::unique_ptr<World> world;
  CharacterId id;
  CharacterState state;
  std::vector<Eigen::Vector3d> tau;
  std::vector<PdGains> gains;

  explicit StandingRun(const std::string& backend) : world(backends().create(backend)) {
    const CharacterModel& m = default_character();
    id = world->add_character(m, m.default_pose);
    gains = soccerbiped::testing::holding_gains(m);
    world->read_character_state(id, &state);
  }

  void step(const Eigen::Vector3d& push_W = Eigen::Vector3d::Zero()) {
    const CharacterModel& m = default_character();
    soccerbiped::testing::hold_pose_torques(m, state, m.default_pose, gains, &tau);
    world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    if (!push_W.isZero()) world->add_body_force(id, m.root, push_W);
    world->step(kDt);
    world->read_character_state(id, &state);
  }
};

}  // namespace

TEST_CASE("the default character has the same mass, DOF and default-pose COM on every engine") {
  const CharacterModel& m = default_character();
  CHECK(m.total_mass() == Approx(90.0).margin(1e-9));
  CHECK(m.internal_dof() == 28);
  const Eigen::Vector3d com_fk = center_of_mass(m, forward_kinematics(m, m.default_pose));
  std::map<std::string, Eigen::Vector3d> coms;
  for (const std::string& backend : backend_names()) {
    INFO("backend " << backend);
    auto world = backends().create(backend);
    const CharacterId id = world->add_character(m, m.default_pose);
    CharacterState s;
    world->read_character_state(id, &s);
    REQUIRE(s.bodies.size() == 15);
    REQUIRE(s.joints.size() == 14);
    CHECK(world->character_model(id).internal_dof() == 28);
    coms[backend] = s.p_WCom;
    CHECK((s.p_WCom - com_fk).norm() < 1e-6);
    // Every joint starts at the pose's coordinates.
    for (std::size_t j = 0; j < m.joints.size(); ++j)
      CHECK(s.joints[j].q_PC.angularDistance(joint_rotation(m.joints[j], m.default_pose.joint_coordinates[j])) < 1e-9);
  }
  for (const auto& [a, ca] : coms)
    for (const auto& [b, cb] : coms) CHECK((ca - cb).norm() < 1e-3);
}

TEST_CASE("snapshot: parent orientation times relative orientation is the child's") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  StandingRun run(backend);
  for (int i = 0; i < 600; ++i) run.step(i > 200 && i < 400 ? Eigen::Vector3d(0, 150, 0) : Eigen::Vector3d::Zero());
  const CharacterModel& m = default_character();
  const CharacterState& s = run.state;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    INFO("joint " << m.joints[j].name);
    const BodyState& p = s.bodies[m.joints[j].parent];
    const BodyState& c = s.bodies[m.joints[j].child];
    CHECK((p.q_WB * s.joints[j].q_PC).angularDistance(c.q_WB) < 1e-9);
    CHECK((p.w_WB + p.q_WB * s.joints[j].w_PC_P - c.w_WB).norm() < 1e-9);
    // The joint holds: its anchor seen from the child is where the parent has it.
    const Eigen::Vector3d anchor_from_child = c.p_WB + c.q_WB * m.joints[j].anchor_C;
    CHECK((anchor_from_child - s.joints[j].anchor_W).norm() < 1e-3);
  }
}

TEST_CASE("standing on PD: vertical ground reaction equals the weight") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  StandingRun run(backend);
  const CharacterModel& m = default_character();
  double sum_fz = 0.0;
  int n = 0;
  for (int i = 0; i < 6000; ++i) {  // 3 s; average over the last second
    run.step();
    if (i >= 4000) {
      sum_fz += run.state.foot_grf_W[0].z() + run.state.foot_grf_W[1].z();
      ++n;
    }
  }
  CHECK(sum_fz / n == Approx(m.total_mass() * 9.8).epsilon(0.02));
  CHECK(run.state.bodies[m.root].p_WB.z() > 1.0);  // still upright
  // Only the feet touch the ground.
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    if (m.bodies[b].foot == FootSide::kNone) CHECK_FALSE(run.state.bodies[b].contact.touches_ground);
  CHECK(run.state.bodies[m.body_index("lFoot")].contact.touches_ground);
  CHECK(run.state.bodies[m.body_index("rFoot")].contact.touches_ground);
}

TEST_CASE("friction holds a gently pushed character: the ground pushes back") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  StandingRun run(backend);
  const Eigen::Vector3d push(30.0, -20.0, 0.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = 0; i < 8000; ++i) {
    run.step(i >= 2000 ? push : Eigen::Vector3d::Zero());
    if (i >= 6000) {
      sum += run.state.foot_grf_W[0] + run.state.foot_grf_W[1];
      ++n;
    }
  }
  const Eigen::Vector3d mean = sum / n;
  CHECK(mean.x() == Approx(-push.x()).epsilon(0.1));
  CHECK(mean.y() == Approx(-push.y()).epsilon(0.1));
}

TEST_CASE("the same run twice in one process gives bit-identical snapshots") {
  const std::string backend = GENERATE(from_range(backend_names()));
  INFO("backend " << backend);
  auto run_once = [&] {
    StandingRun run(backend);
    BallState b0;
    b0.p_WBl = Eigen::Vector3d(0.6, 0.05, 0.5);
    b0.v_WBl = Eigen::Vector3d(-1.0, 0.0, 0.0);
    run.world->add_ball(BallParams{}, b0);
    for (int i = 0; i < 4000; ++i)  // 2 s with a push and a ball thrown at the legs
      run.step(i > 1000 && i < 1400 ? Eigen::Vector3d(120, 60, 0) : Eigen::Vector3d::Zero());
    return run.state;
  };
  const CharacterState a = run_once();
  const CharacterState b = run_once();
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    INFO("body " << i);
    CHECK(std::memcmp(a.bodies[i].p_WB.data(), b.bodies[i].p_WB.data(), sizeof(double) * 3) == 0);
    CHECK(std::memcmp(a.bodies[i].q_WB.coeffs().data(), b.bodies[i].q_WB.coeffs().data(), sizeof(double) * 4) == 0);
    CHECK(std::memcmp(a.bodies[i].v_WB.data(), b.bodies[i].v_WB.data(), sizeof(double) * 3) == 0);
    CHECK(std::memcmp(a.bodies[i].w_WB.data(), b.bodies[i].w_WB.data(), sizeof(double) * 3) == 0);
  }
  // And the run did something: the push moved the character.
  CHECK(a.bodies[0].v_WB.norm() + (a.bodies[0].p_WB - default_character().default_pose.p_WR).norm() > 1e-3);
}

namespace soccerbiped::contract::anchors {
int character() { return 1; }
}  // namespace soccerbiped::contract::anchors
