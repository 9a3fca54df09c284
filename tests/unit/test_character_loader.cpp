// Character files: the default biped's numbers, and one test per kind of bad data.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"

using soccerbiped::CharacterModel;
using soccerbiped::DataError;
using soccerbiped::default_character;
using soccerbiped::default_character_json;
using soccerbiped::parse_character;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::StartsWith;

namespace {

nlohmann::json biped_doc() { return nlohmann::json::parse(default_character_json()); }

// The message of the DataError that parsing `doc` as "biped90.json" throws.
std::string error_for(const nlohmann::json& doc) {
  try {
    parse_character(doc.dump(), "biped90.json");
  } catch (const DataError& e) {
    return e.what();
  }
  FAIL("no DataError thrown");
  return {};
}

}  // namespace

TEST_CASE("the default character is the seed's 90 kg, 15-body, 28-DOF biped") {
  const CharacterModel& m = default_character();
  CHECK(m.name == "biped90");
  CHECK(m.bodies.size() == 15);
  CHECK(m.joints.size() == 14);
  CHECK(m.internal_dof() == 28);
  CHECK(m.total_mass() == Approx(90.0).margin(1e-9));
  CHECK(m.bodies[m.root].name == "pelvis");

  auto mass_of = [&](std::initializer_list<const char*> names) {
    double sum = 0;
    for (const char* n : names) sum += m.bodies.at(m.body_index(n)).mass;
    return sum;
  };
  // Seed paper: 70 kg trunk with arms, 5 kg upper legs, 4 kg lower legs, 1 kg feet with toes.
  CHECK(mass_of({"pelvis", "torso", "head", "lUpperArm", "rUpperArm", "lLowerArm", "rLowerArm"}) ==
        Approx(70.0).margin(1e-9));
  CHECK(mass_of({"lUpperLeg"}) == Approx(5.0));
  CHECK(mass_of({"rLowerLeg"}) == Approx(4.0));
  CHECK(mass_of({"lFoot", "lToes"}) == Approx(1.0));
  CHECK(mass_of({"rFoot", "rToes"}) == Approx(1.0));
  CHECK(m.bodies[m.body_index("lToes")].foot == soccerbiped::FootSide::kLeft);
  CHECK(m.bodies[m.body_index("rFoot")].foot == soccerbiped::FootSide::kRight);
  CHECK(m.bodies[m.body_index("lLowerLeg")].foot == soccerbiped::FootSide::kNone);
}

TEST_CASE("joints are ordered parent first") {
  const CharacterModel& m = default_character();
  std::vector<bool> placed(m.bodies.size(), false);
  placed[m.root] = true;
  for (const auto& j : m.joints) {
    CHECK(placed[j.parent]);
    placed[j.child] = true;
  }
}

TEST_CASE("the data file on disk is the built-in default") {
  const CharacterModel m =
      soccerbiped::load_character_file(SOCCERBIPED_SOURCE_DATA_DIR "/characters/biped90.json");
  const CharacterModel& d = default_character();
  REQUIRE(m.bodies.size() == d.bodies.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) CHECK(m.bodies[i].mass == d.bodies[i].mass);
  CHECK(m.total_mass() == d.total_mass());
}

TEST_CASE("the default feet carry the seed's penalty contact points: the sole's four corners and the toe") {
  const CharacterModel& m = default_character();
  for (const char* name : {"lFoot", "rFoot"}) {
    const auto& points = m.bodies[m.body_index(name)].contact_points_B;
    REQUIRE(points.size() == 4);
    for (const Eigen::Vector3d& p : points) CHECK(p.z() == Approx(-0.033));  // the sole
  }
  CHECK(m.bodies[m.body_index("lToes")].contact_points_B.size() == 1);
  CHECK(m.bodies[m.body_index("pelvis")].contact_points_B.empty());
  CHECK(m.has_contact_points());
  CHECK(m.penalty_contact.k_normal == 1e5);
  CHECK(m.penalty_contact.mu == 0.8);
}

TEST_CASE("bad penalty contact data names file, path and value") {
  const int foot = default_character().body_index("lFoot");
  SECTION("a contact point outside its body's shapes") {
    auto doc = biped_doc();
    doc["bodies"][foot]["contact_points"][2] = {0.2, 0.0, -0.033};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/" + std::to_string(foot) +
                                      "/contact_points/2: contact point (0.2, 0, -0.033) lies outside every shape of "
                                      "body 'lFoot'"));
  }
  SECTION("a point just outside the tolerance is refused, one on the surface is taken") {
    auto doc = biped_doc();
    doc["bodies"][foot]["contact_points"][0] = {-0.09, -0.025, -0.0332};
    CHECK_THAT(error_for(doc), Contains("lies outside every shape"));
    doc["bodies"][foot]["contact_points"][0] = {-0.09, -0.025, -0.03305};
    CHECK_NOTHROW(parse_character(doc.dump(), "biped90.json"));
  }
  SECTION("negative stiffness") {
    auto doc = biped_doc();
    doc["penalty_contact"]["k_normal"] = -1e5;
    CHECK_THAT(error_for(doc), Equals("biped90.json: /penalty_contact/k_normal: must be > 0, got -100000"));
    doc = biped_doc();
    doc["penalty_contact"]["d_tangent"] = -3.0;
    CHECK_THAT(error_for(doc), Equals("biped90.json: /penalty_contact/d_tangent: must be >= 0, got -3"));
  }
  SECTION("a misspelt law parameter") {
    auto doc = biped_doc();
    doc["penalty_contact"]["k_norma"] = 1e5;
    CHECK_THAT(error_for(doc), Contains("/penalty_contact/k_norma"));
  }
  SECTION("a point that is not three numbers") {
    auto doc = biped_doc();
    doc["bodies"][foot]["contact_points"][1] = {0.0, 0.0};
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/" + std::to_string(foot) + "/contact_points/1:"));
  }
}

TEST_CASE("bad character data names file, path and reason") {
  SECTION("missing field") {
    auto doc = biped_doc();
    doc["bodies"][2].erase("mass");
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/2: missing field 'mass'"));
  }
  SECTION("wrong type") {
    auto doc = biped_doc();
    doc["bodies"][0]["mass"] = "heavy";
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/0/mass: expected a number, got a string"));
  }
  SECTION("negative mass") {
    auto doc = biped_doc();
    doc["bodies"][4]["mass"] = -1.5;
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/4/mass: must be in [0.0001, 100000] kg, got -1.5"));
  }
  SECTION("a mass, inertia or shape no engine simulates stably (ODE aborted on a 1e-300 kg pelvis)") {
    auto doc = biped_doc();
    doc["bodies"][0]["mass"] = 1e-300;
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/0/mass: must be in [0.0001, 100000] kg, got 1e-300"));
    doc = biped_doc();
    doc["bodies"][1]["inertia"][2] = 1e7;
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/1/inertia/2: must be in [1e-10, 100000] kg·m², got"));
    doc = biped_doc();
    doc["bodies"][2]["shapes"][0]["radius"] = 50.0;
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/2/shapes/0/radius: must be in [0.0001, 10] m"));
  }
  SECTION("unknown joint type") {
    auto doc = biped_doc();
    doc["joints"][1]["type"] = "slider";
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /joints/1/type: unknown joint type 'slider'"));
  }
  SECTION("unknown parent") {
    auto doc = biped_doc();
    doc["joints"][5]["parent"] = "nose";
    CHECK_THAT(error_for(doc), Equals("biped90.json: /joints/5/parent: unknown parent body 'nose'"));
  }
  SECTION("limits reversed") {
    auto doc = biped_doc();
    doc["joints"][3]["limits"] = {{0.4, 0.2}};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /joints/3/limits: lower 0.4 > upper 0.2"));
  }
  SECTION("limits reversed on one axis of a ball joint") {
    auto doc = biped_doc();
    doc["joints"][0]["limits"][2] = {0.5, -0.5};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /joints/0/limits/2: lower 0.5 > upper -0.5"));
  }
  SECTION("malformed JSON") {
    std::string text = default_character_json();
    text.resize(text.size() / 2);
    try {
      parse_character(text, "biped90.json");
      FAIL("no DataError thrown");
    } catch (const DataError& e) {
      CHECK_THAT(std::string(e.what()), StartsWith("biped90.json: malformed JSON at byte"));
      CHECK(e.source() == "biped90.json");
    }
  }
  SECTION("a joint anchor or a start position whose arithmetic would overflow") {
    auto doc = biped_doc();
    doc["joints"][6]["anchor_in_parent"][2] = -1e308;  // accepted once; the penalty law's depth became inf
    CHECK_THAT(error_for(doc), Equals("biped90.json: /joints/6/anchor_in_parent: a coordinate beyond ±10 m of the body frame"));
    doc = biped_doc();
    doc["default_pose"]["root_position"][0] = 1e300;
    CHECK_THAT(error_for(doc), Equals("biped90.json: /default_pose/root_position: a coordinate beyond ±10000 m of the field's origin"));
  }
  SECTION("a misspelt field is named, not ignored") {
    auto doc = biped_doc();
    doc["bodies"][3]["mas"] = 2.0;
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/3/mas: unknown field 'mas'"));
    doc = biped_doc();
    doc["default_pose"]["colour"] = "red";
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /default_pose/colour: unknown field"));
  }
  SECTION("a description or an _-prefixed comment is free text anywhere") {
    auto doc = biped_doc();
    doc["bodies"][0]["description"] = "the pelvis";
    doc["joints"][2]["_comment"] = {{"why", "measured"}};
    CHECK_NOTHROW(parse_character(doc.dump(), "biped90.json"));
  }
  SECTION("wrong array length") {
    auto doc = biped_doc();
    doc["bodies"][1]["inertia"] = {0.1, 0.2};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/1/inertia: expected 3 elements, got 2"));
  }
  SECTION("inertia that no rigid body has") {
    auto doc = biped_doc();
    doc["bodies"][1]["inertia"] = {1.0, 0.1, 0.1};
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/1/inertia: moment 0 = 1 exceeds"));
  }
  SECTION("duplicate body name") {
    auto doc = biped_doc();
    doc["bodies"][2]["name"] = "torso";
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/2/name: duplicate body name 'torso'"));
  }
  SECTION("a body with two parent joints") {
    auto doc = biped_doc();
    doc["joints"][1]["child"] = "lUpperArm";
    CHECK_THAT(error_for(doc), Contains("body 'lUpperArm' already has parent joint"));
  }
  SECTION("a body no joint reaches") {
    auto doc = biped_doc();
    doc["joints"].erase(1);  // torso_head: the head is left without a parent
    CHECK_THAT(error_for(doc), Contains("both lack a parent joint"));
  }
  SECTION("unknown shape type") {
    auto doc = biped_doc();
    doc["bodies"][0]["shapes"][0]["type"] = "cone";
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /bodies/0/shapes/0/type: unknown shape type 'cone'"));
  }
  SECTION("perpendicular axes required") {
    auto doc = biped_doc();
    doc["joints"][0]["axes"][1] = {0.0, 1.0, 0.1};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /joints/0/axes/1: must be perpendicular to the first axis"));
  }
  SECTION("default pose outside the limits") {
    auto doc = biped_doc();
    doc["default_pose"]["joints"]["lElbow"] = {0.5};
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /default_pose/joints/lElbow: coordinate 0 = 0.5 is outside"));
  }
  SECTION("default pose names an unknown joint") {
    auto doc = biped_doc();
    doc["default_pose"]["joints"]["tail"] = {0.0};
    CHECK_THAT(error_for(doc), Equals("biped90.json: /default_pose/joints/tail: unknown joint 'tail'"));
  }
  SECTION("wrong schema") {
    auto doc = biped_doc();
    doc["schema"] = "soccerbiped.character/9";
    CHECK_THAT(error_for(doc), StartsWith("biped90.json: /schema: unsupported schema"));
  }
  SECTION("NaN is not a number here") {
    auto doc = biped_doc();
    doc["bodies"][3]["mass"] = nullptr;  // JSON has no NaN; null is what NaN dumps as
    CHECK_THAT(error_for(doc), Equals("biped90.json: /bodies/3/mass: expected a number, got null"));
  }
}

TEST_CASE("an unreadable character file names the path") {
  CHECK_THROWS_WITH(soccerbiped::load_character_file("/nonexistent/dir/biped.json"),
                    Equals("/nonexistent/dir/biped.json: cannot open file for reading"));
}
