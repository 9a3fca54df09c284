// PenaltyGround without an engine: a recording world stands in for one.

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "recording_world.hpp"

using namespace soccerbiped;
using soccerbiped::testing::RecordingWorld;
using Catch::Matchers::Contains;

namespace {

// The default biped in its default pose, lowered by `sink` [m] below where
// its lowest contact point touches the plane, moving at v_W.
CharacterState sunk_state(const CharacterModel& m, double sink, const Eigen::Vector3d& v_W) {
  std::vector<BodyPose> poses = forward_kinematics(m, m.default_pose);
  double lowest = 1e9;
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    for (const Eigen::Vector3d& p_B : m.bodies[b].contact_points_B)
      lowest = std::min(lowest, (poses[b].p_WB + poses[b].q_WB * p_B).z());
  CharacterState s;
  s.resize_for(m);
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    s.bodies[b].p_WB = poses[b].p_WB - Eigen::Vector3d(0, 0, lowest + sink);
    s.bodies[b].q_WB = poses[b].q_WB;
    s.bodies[b].v_WB = v_W;
  }
  complete_character_state(m, &s);
  return s;
}

}  // namespace

TEST_CASE("penalty ground: the feet leave the engine's ground and every point pushes back as the law says", "[penalty]") {
  const CharacterModel& m = default_character();
  RecordingWorld world;
  const CharacterId id = world.add_character(m, m.default_pose);
  PenaltyGround ground(&world, id, m);

  // Exactly the four foot and toe bodies are switched off, each once.
  std::vector<int> off;
  for (const auto& [body, enabled] : world.ground_switches) {
    CHECK_FALSE(enabled);
    off.push_back(body);
  }
  CHECK(off == std::vector<int>{m.body_index("lFoot"), m.body_index("lToes"), m.body_index("rFoot"),
                                m.body_index("rToes")});
  CHECK(ground.points().size() == 10);

  const double sink = 0.002;  // [m] below the lowest point
  const CharacterState s = sunk_state(m, sink, Eigen::Vector3d::Zero());
  ground.apply(s);
  REQUIRE_FALSE(world.forces.empty());
  for (const RecordingWorld::Force& f : world.forces) {
    INFO("body " << m.bodies[f.body].name << " point z " << f.p_W.z());
    CHECK(f.p_W.z() < 0.0);  // only points below the plane push
    CHECK(f.f_W.z() == Approx(m.penalty_contact.k_normal * -f.p_W.z()));
    CHECK(f.f_W.head<2>().norm() == Approx(0.0).margin(1e-9));  // at rest: no friction
  }
  const double deepest = std::min_element(world.forces.begin(), world.forces.end(), [](const auto& a, const auto& b) {
                           return a.p_W.z() < b.p_W.z();
                         })->p_W.z();
  CHECK(deepest == Approx(-sink));
}

TEST_CASE("penalty ground: the snapshot reports the applied forces as the feet's ground contact", "[penalty]") {
  const CharacterModel& m = default_character();
  RecordingWorld world;
  const CharacterId id = world.add_character(m, m.default_pose);
  PenaltyGround ground(&world, id, m);
  CharacterState s = sunk_state(m, 0.003, Eigen::Vector3d(0.0, 0.0, -0.05));
  ground.apply(s);
  ground.report_into(&s);

  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  for (const RecordingWorld::Force& f : world.forces) applied += f.f_W;
  CHECK((s.foot_grf_W[0] + s.foot_grf_W[1] - applied).norm() == Approx(0.0).margin(1e-9));
  CHECK(s.foot_grf_W[0].z() > 0.0);
  CHECK(s.foot_grf_W[1].z() > 0.0);
  CHECK(s.bodies[m.body_index("lFoot")].contact.touches_ground);
  CHECK_FALSE(s.bodies[m.body_index("pelvis")].contact.touches_ground);
  // Sinking adds the damper: more than the springs alone.
  double springs = 0.0;
  for (const PenaltyPoint& p : ground.points())
    if (p.p_W.z() < 0) springs += m.penalty_contact.k_normal * -p.p_W.z();
  CHECK(applied.z() > springs);
}

TEST_CASE("penalty ground: a character without contact points is refused by name", "[penalty]") {
  CharacterModel m = default_character();
  for (BodyDef& b : m.bodies) b.contact_points_B.clear();
  RecordingWorld world;
  const CharacterId id = world.add_character(m, m.default_pose);
  CHECK_THROWS_WITH(PenaltyGround(&world, id, m), Contains("character 'biped90' has no contact points"));
}

TEST_CASE("penalty ground: a backend that cannot keep a body off its ground is named", "[penalty]") {
  const CharacterModel& m = default_character();
  RecordingWorld world;
  world.can_switch = false;  // World::set_ground_contact's default, as a backend written before it
  const CharacterId id = world.add_character(m, m.default_pose);
  CHECK_THROWS_WITH(PenaltyGround(&world, id, m),
                    Contains("--contact: recording: this backend cannot switch off a body's ground contact"));
}

TEST_CASE("penalty ground: a law too stiff for the step is warned about per foot", "[penalty]") {
  CharacterModel m = default_character();
  CHECK(penalty_stability_warnings(m, 0.0005).empty());
  m.penalty_contact.d_normal = 6000.0;  // J2D's, meant for 20 kHz
  const std::vector<std::string> warnings = penalty_stability_warnings(m, 0.0005);
  REQUIRE(warnings.size() == 2);
  CHECK_THAT(warnings[0], Contains("left foot") && Contains("d_normal 6000"));
  CHECK_THAT(warnings[1], Contains("right foot"));
  CHECK(penalty_stability_warnings(m, 5e-5).empty());
}

TEST_CASE("contact models are named engine and penalty — anything else is an error naming the source") {
  CHECK(parse_contact_model("engine", "--contact") == ContactModel::kEngine);
  CHECK(parse_contact_model("penalty", "--contact") == ContactModel::kPenalty);
  CHECK(std::string(contact_model_name(ContactModel::kPenalty)) == "penalty");
  CHECK_THROWS_WITH(parse_contact_model("springs", "--contact"),
                    Contains("--contact: springs: unknown contact model (expected engine or penalty)"));
}
