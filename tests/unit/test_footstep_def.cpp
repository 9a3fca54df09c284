// The controller file's footstep section: read, defaulted and checked.

#include <string>

#include <catch2/catch.hpp>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"

using namespace soccerbiped;

namespace {

std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string error_for(const std::string& text) {
  try {
    parse_walk_controller(text, "walk.json", default_character());
  } catch (const DataError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("the controller file's footstep settings are read and checked") {
  const std::string text = default_walk_controller_json();
  const FootstepDef read = parse_walk_controller(text, "walk.json", default_character()).footstep;
  CHECK(read.time_scale_min == 0.6);
  CHECK(read.time_scale_max == 1.6);
  CHECK(read.length_rate == 0.5);
  CHECK(read.width_gain == 0.3);
  const std::string gain = "\"width_gain\": 0.3";
  CHECK(parse_walk_controller(with(text, gain, "\"width_gain\": 0.1"), "walk.json", default_character())
            .footstep.width_gain == 0.1);
  CHECK(error_for(with(text, gain, "\"width_gain\": 2")) == "walk.json: /footstep/width_gain: must be in [0, 1], got 2");
  CHECK(error_for(with(text, "\"length_rate\": 0.5", "\"length_rate\": -0.1")) ==
        "walk.json: /footstep/length_rate: must be in [0, 1], got -0.1");
  // A range that cannot keep the walk's own step time.
  CHECK(error_for(with(text, "[0.6, 1.6]", "[1.2, 1.6]")) ==
        "walk.json: /footstep/time_scale: must contain 1, got [1.2, 1.6]");
  CHECK_THAT(error_for(with(text, "[0.6, 1.6]", "[0.6]")), Catch::Matchers::StartsWith("walk.json: /footstep/time_scale"));
  CHECK_THAT(error_for(with(text, "[0.6, 1.6]", "[0, 1.6]")),
             Catch::Matchers::StartsWith("walk.json: /footstep/time_scale/0: must be > 0"));
}

TEST_CASE("a controller file without a footstep section takes the defaults") {
  const std::string text = default_walk_controller_json();
  const std::size_t from = text.find("  \"footstep\": {");
  REQUIRE(from != std::string::npos);
  const std::size_t to = text.find("},\n", from) + 3;
  std::string without = text;
  without.erase(from, to - from);
  const FootstepDef d = parse_walk_controller(without, "walk.json", default_character()).footstep;
  const FootstepDef defaults;
  CHECK(d.time_scale_min == defaults.time_scale_min);
  CHECK(d.length_bias_limit == defaults.length_bias_limit);
  CHECK(d.width_bias_limit == defaults.width_bias_limit);
}

TEST_CASE("the footstep walk's turning options are off unless the file turns them on, and must be true or false") {
  const std::string text = capture_point_walk_controller_json();
  const CharacterModel feet = human_feet_character();
  const auto parse = [&](const std::string& t) { return parse_walk_controller(t, "walk.json", feet).capture_point; };
  const CapturePointDef shipped = parse(text);
  CHECK_FALSE(shipped.turn_preview);
  CHECK_FALSE(shipped.cop_within_sole);
  CHECK(shipped.cop_load_floor == 0.0);
  const std::string last = "\"gravity_feedforward\": true";
  const CapturePointDef on = parse(
      with(text, last, last + ", \"turn_preview\": true, \"cop_within_sole\": true, \"cop_load_floor\": 0.7"));
  CHECK(on.turn_preview);
  CHECK(on.cop_within_sole);
  CHECK(on.cop_load_floor == Approx(0.7));
  const auto error_of = [&](const std::string& t) {
    try {
      parse(t);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error_of(with(text, last, last + ", \"turn_preview\": 1")),
             Catch::Matchers::StartsWith("walk.json: /capture_point/turn_preview"));
  // The load floor is a share of the weight.
  for (const char* bad : {"1.2", "-0.1", "\"high\""})
    CHECK_THAT(error_of(with(text, last, last + ", \"cop_load_floor\": " + bad)),
               Catch::Matchers::StartsWith("walk.json: /capture_point/cop_load_floor"));
}

TEST_CASE("the footstep walk's stance knee rate is off in the shipped file, is read when set, and a negative rate is refused") {
  const std::string text = capture_point_walk_controller_json();
  const CharacterModel feet = human_feet_character();
  const auto parse = [&](const std::string& t) { return parse_walk_controller(t, "walk.json", feet).capture_point; };
  CHECK(parse(text).stance_knee_rate == 0.0);  // shipped off (opt-in)
  const std::string shipped = "\"stance_knee_rate\": 0";
  REQUIRE(text.find(shipped) != std::string::npos);
  CHECK(parse(with(text, shipped, "\"stance_knee_rate\": 10")).stance_knee_rate == 10.0);
  try {
    parse(with(text, shipped, "\"stance_knee_rate\": -1"));
    FAIL("a negative stance_knee_rate was accepted");
  } catch (const DataError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Matchers::StartsWith("walk.json: /capture_point/stance_knee_rate"));
  }
}

TEST_CASE("the sole twist radius: 0.03 m in the footstep walk's file, unbounded in the SIMBICON walk's, a negative one refused") {
  const std::string text = capture_point_walk_controller_json();
  const CharacterModel feet = human_feet_character();
  const auto parse = [&](const std::string& t) { return parse_walk_controller(t, "walk.json", feet); };
  CHECK(parse(text).sole_twist_radius == Approx(0.03));
  CHECK(default_walk_controller(default_character()).sole_twist_radius == 0.0);
  const std::string shipped = "\"sole_twist_radius\": 0.03";
  REQUIRE(text.find(shipped) != std::string::npos);
  try {
    parse(with(text, shipped, "\"sole_twist_radius\": -0.01"));
    FAIL("a negative sole_twist_radius was accepted");
  } catch (const DataError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Matchers::StartsWith("walk.json: /sole_twist_radius"));
  }
}
