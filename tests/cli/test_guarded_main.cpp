#include <catch2/catch.hpp>

#include <stdexcept>

#include "example_cli.hpp"

using soccerbiped::DataError;
using soccerbiped::examples::guarded_main;

namespace {

template <typename Body>
int run(Body body, std::vector<std::string> args = {}) {
  CLI::App app("test", "prog");
  double x = 0;
  app.add_option("--x", x);
  std::vector<char*> argv{const_cast<char*>("prog")};
  for (std::string& a : args) argv.push_back(a.data());
  return guarded_main(app, static_cast<int>(argv.size()), argv.data(), body);
}

}  // namespace

TEST_CASE("guarded_main ends every exception in an exit status, never std::terminate", "[cli]") {
  CHECK(run([] { return 0; }) == 0);
  CHECK(run([] { return 1; }) == 1);
  CHECK(run([]() -> int { throw DataError("f.json", "/a", "bad"); }) == soccerbiped::examples::kExitBadInput);
  CHECK(run([] { return 0; }, {"--x", "abc"}) == 2);  // CLI11's own refusal
  CHECK(run([]() -> int { throw std::logic_error("a bug"); }) == soccerbiped::examples::kExitInternalError);
  CHECK(run([]() -> int { throw std::bad_alloc(); }) == 3);
  CHECK(run([]() -> int { throw 42; }) == 3);
}
