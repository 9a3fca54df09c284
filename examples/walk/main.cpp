// soccerbiped-walk: the SIMBICON walk with speed, heading, turns and pushes.
// Exit status: 0 no fall, 1 fell, 2 bad input.

#include "example_cli.hpp"
#include "soccerbiped/cli_values.hpp"
#include "soccerbiped_builtin_backends.hpp"

int main(int argc, char** argv) {
  using namespace soccerbiped;
  CLI::App app("Walk the biped: SIMBICON gait with balance feedback, speed and heading control.",
               "soccerbiped-walk");
  examples::CommonOptions common;
  examples::add_common_options(app, common);
  double speed = -1.0, heading = 0.0;
  std::vector<std::string> turns, speeds;
  app.add_option("--speed", speed, "forward speed [m/s] (default: the controller's)");
  app.add_option("--heading", heading, "heading to walk [rad], about z")->capture_default_str();
  app.add_option("--turn", turns, "T,RAD: from time T walk with heading RAD; repeatable");
  app.add_option("--speed-at", speeds, "T,V: from time T walk at V m/s; repeatable");

  return examples::guarded_main(app, argc, argv, [&] {
    WalkScenario s;
    examples::apply_common_options(common, &s);
    if (app.count("--speed")) s.speed = require_finite(speed, "--speed");
    s.command.heading = require_finite(heading, "--heading");
    for (const std::string& t : turns) {
      const auto v = parse_number_list(t, 2, "--turn");
      s.headings.push_back({v[0], v[1]});
    }
    for (const std::string& t : speeds) {
      const auto v = parse_number_list(t, 2, "--speed-at");
      s.speeds.push_back({v[0], v[1]});
    }
    return examples::finish(common, run_walk_scenario(s, builtin_backends()));
  });
}
