// soccerbiped-walk: the SIMBICON walk with speed, heading, turns and pushes.
// Exit status: 0 no fall, 1 fell, 2 bad input.

#include "example_cli.hpp"
#include "soccerbiped/cli_values.hpp"
#include "soccerbiped/data_error.hpp"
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
  std::vector<std::string> laterals;
  app.add_option("--sideways-at", laterals, "T,V: from time T step sideways at V m/s (+ left); repeatable");
  std::string fel;
  double gain_scale = 1.0;
  std::string fel_load, fel_save;
  app.add_option("--fel", fel, "feedback error learning: on|off (default: the controller's)");
  app.add_option("--gain-scale", gain_scale, "multiply every PD gain (e.g. 0.5 for low-gain control)")->capture_default_str();
  app.add_option("--fel-load", fel_load, "start from learned feed-forward tables (JSON)");
  app.add_option("--fel-save", fel_save, "write the learned tables at the end (JSON)");

  return examples::guarded_main(app, argc, argv, [&] {
    WalkScenario s;
    examples::apply_common_options(common, &s);
    if (app.count("--speed")) s.speed = require_finite(speed, "--speed");
    s.command.heading = require_finite(heading, "--heading");
    if (fel == "on") s.fel = true;
    else if (fel == "off") s.fel = false;
    else if (!fel.empty()) throw DataError("--fel", fel, "expected on or off");
    s.gain_scale = require_positive(gain_scale, "--gain-scale");
    s.fel_load_path = fel_load;
    s.fel_save_path = fel_save;
    for (const std::string& t : turns) {
      const auto v = parse_number_list(t, 2, "--turn");
      s.headings.push_back({v[0], v[1]});
    }
    for (const std::string& t : laterals) {
      const auto v = parse_number_list(t, 2, "--sideways-at");
      s.lateral_speeds.push_back({v[0], v[1]});
    }
    for (const std::string& t : speeds) {
      const auto v = parse_number_list(t, 2, "--speed-at");
      s.speeds.push_back({v[0], v[1]});
    }
    return examples::finish(common, run_walk_scenario(s, builtin_backends()));
  });
}
