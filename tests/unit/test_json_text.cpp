#include <catch2/catch.hpp>

#include <string>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/json_text.hpp"

using Catch::Matchers::Contains;
using soccerbiped::DataError;
using soccerbiped::parse_json_text;

namespace {

DataError refusal(const std::string& text) {
  try {
    parse_json_text(text, "f.json");
  } catch (const DataError& e) {
    return e;
  }
  FAIL("accepted: " << text);
  throw;  // unreachable
}

}  // namespace

TEST_CASE("parse_json_text refuses what the JSON library would throw on, as a DataError naming where",
          "[json]") {
  SECTION("malformed text: its byte position") {
    const DataError e = refusal(R"({"a": 1,})");
    CHECK(e.source() == "f.json");
    CHECK_THAT(e.reason(), Contains("malformed JSON at byte 9"));
  }
  SECTION("a number past double's range") {
    CHECK_THAT(refusal(R"({"mass": 1e999})").reason(), Contains("number out of range"));
    CHECK_THAT(refusal(R"([-1e400])").reason(), Contains("number out of range"));
  }
  SECTION("a key given twice in one object: the path of the second") {
    const DataError e = refusal(R"({"joints": [{"name": "hip"}, {"name": "knee", "kp": 1, "name": "x"}]})");
    CHECK(e.path() == "/joints/1/name");
    CHECK_THAT(e.reason(), Contains("duplicate key 'name'"));
    // The same key in two objects is fine.
    CHECK(parse_json_text(R"([{"a": 1}, {"a": 2}])", "f.json")[1]["a"] == 2);
  }
  SECTION("nesting deeper than the bound; up to it is fine") {
    const int n = soccerbiped::kMaxJsonDepth;
    CHECK_NOTHROW(parse_json_text(std::string(n, '[') + std::string(n, ']'), "f.json"));
    const DataError e = refusal(std::string(n + 1, '[') + std::string(n + 1, ']'));
    CHECK_THAT(e.reason(), Contains("nested deeper than"));
    CHECK(e.path() == "/0" + [&] { std::string p; for (int i = 1; i < n; ++i) p += "/0"; return p; }());
  }
  SECTION("paths escape / and ~ (RFC 6901)") {
    CHECK(refusal(R"({"a/b": {"c~d": 1, "c~d": 2}})").path() == "/a~1b/c~0d");
  }
}
