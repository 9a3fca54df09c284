// soccerbiped-view: watch a walk, dribble or kick live in an OpenGL window, or
// render it headless (a screenshot, PNG frames), or replay a --trace file.
// Exit status: 0 done, 1 no OpenGL display, 2 bad input, 3 internal error (please report).

#include <cmath>
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "example_cli.hpp"
#include "gl_window.hpp"
#include "soccerbiped_programs/cli_values.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped_builtin_backends.hpp"
#include "viewer_app.hpp"

namespace {

using soccerbiped::DataError;

bool on_off(const std::string& value, const std::string& option) {
  if (value == "on") return true;
  if (value == "off") return false;
  throw DataError(option, value, "expected on or off");
}

void probe_writable(const std::string& path, const std::string& option) {
  std::ofstream probe(path, std::ios::app);
  if (!probe) throw DataError(option, path, "cannot open file for writing");
}

// Options that belong to other scenarios are an error, not silently ignored.
void reject(const CLI::App& app, const std::vector<std::string>& options, const std::string& why) {
  for (const std::string& name : options)
    if (app.count(name)) throw DataError(name, "", why);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace soccerbiped;
  CLI::App app("Watch the biped walk, dribble or kick in an OpenGL window; record it headless; replay a trace.",
               "soccerbiped-view");
  std::string scenario = "walk";
  app.add_option("--scenario", scenario, "what to run: walk|dribble|kick (then the options of that program)")
      ->capture_default_str();
  examples::CommonOptions common;
  examples::add_common_options(app, common, builtin_backends());
  examples::WalkOptions walk;
  examples::add_walk_options(app, walk);
  examples::LearningOptions learning;
  examples::add_learning_options(app, learning);
  examples::SoccerOptions soccer;
  examples::add_soccer_options(app, soccer, /*kick=*/true);

  viewer::ViewerOptions view;
  std::vector<std::string> screenshot;
  std::string camera, ghost = "on", forces = "on", replay, vsync = "on";
  app.add_option("--width", view.width, "image width [px]")->capture_default_str();
  app.add_option("--height", view.height, "image height [px]")->capture_default_str();
  app.add_option("--samples", view.samples,
                 "multisampling (antialiasing) samples, 0 for none (default: 4 offscreen, 0 in a window)");
  app.add_option("--camera", camera, "X,Y,Z,TX,TY,TZ: a fixed camera at X,Y,Z looking at TX,TY,TZ [m] (default: follow the biped)");
  app.add_option("--ghost", ghost, "draw the translucent target pose: on|off")->capture_default_str();
  app.add_option("--forces", forces, "draw the ground force arrows on the feet: on|off")->capture_default_str();
  app.add_option("--screenshot", screenshot, "T FILE.png: render the state at simulated time T [s] offscreen, then exit")
      ->expected(2);
  app.add_option("--record", view.record_dir, "DIR: render offscreen to DIR/frame_00000.png, ... at --record-fps, then exit");
  app.add_option("--record-fps", view.record_fps, "frames per simulated second for --record")->capture_default_str();
  app.add_option("--replay", replay,
                 "TRACE.csv: play back a --trace file instead of running. A trace holds the COM, heading, pelvis height, "
                 "ankles, vertical foot forces and ball, not the body poses: a replay draws a pelvis marker at the COM, "
                 "a heading arrow, the feet at the ankles, their force arrows and the ball (no spin); give the run's "
                 "--scenario, --ball and --goal to draw its goal");
  app.add_option("--vsync", vsync, "window: swap buffers at the display's rate: on|off")->capture_default_str();
  app.add_flag("--quit-at-end", view.quit_at_end, "window: close when the run (or replay) ends, printing the frame rate");
  app.footer(std::string("\n") + viewer::kViewerKeys +
             "Headless (--screenshot, --record) needs an X display too; on a machine without one use xvfb-run -a.\n"
             "Exit status: 0 done, 1 no OpenGL display, 2 bad input, 3 internal error (please report).");

  return examples::guarded_main(app, argc, argv, [&] {
    const std::vector<std::string> walk_only = {"--speed", "--heading", "--turn", "--speed-at", "--sideways-at"};
    const std::vector<std::string> soccer_only = {"--ball", "--goal", "--goal-width", "--walk-controller"};
    const std::vector<std::string> kick_only = {"--target", "--distance"};
    Scenario& s = view.scenario;
    if (scenario == "walk") {
      reject(app, soccer_only, "only for --scenario dribble or kick");
      reject(app, kick_only, "only for --scenario kick");
      examples::apply_common_options(common, builtin_backends(), &s);
      examples::apply_walk_options(app, walk, &s);
      examples::apply_learning_options(learning, &s);
    } else if (scenario == "dribble" || scenario == "kick") {
      const bool kick = scenario == "kick";
      reject(app, walk_only, "only for --scenario walk");
      if (!kick) reject(app, kick_only, "only for --scenario kick");
      if (!app.count("--duration")) common.duration = kick ? 30.0 : 60.0;  // as soccerbiped-dribble/-kick
      s.skill = kick ? ScenarioSkill::kKick : ScenarioSkill::kDribble;
      examples::apply_common_options(common, builtin_backends(), &s);
      examples::apply_soccer_options(common, soccer, s.skill, &s);
      examples::apply_learning_options(learning, &s);
    } else {
      throw DataError("--scenario", scenario, "expected walk, dribble or kick");
    }

    if (view.width < 16 || view.height < 16 || view.width > 8192 || view.height > 8192)
      throw DataError("--width/--height", fmt::format("{}x{}", view.width, view.height), "must be 16 to 8192 pixels");
    if (view.samples < -1 || view.samples > 16) throw DataError("--samples", "", fmt::format("must be 0 to 16, got {}", view.samples));
    view.ghost = on_off(ghost, "--ghost");
    view.forces = on_off(forces, "--forces");
    view.vsync = on_off(vsync, "--vsync");
    if (!camera.empty()) {
      const std::vector<double> v = parse_number_list(camera, 6, "--camera");
      viewer::ViewCamera c;
      c.eye_W = {v[0], v[1], v[2]};
      c.target_W = {v[3], v[4], v[5]};
      if ((c.eye_W - c.target_W).norm() < 1e-3) throw DataError("--camera", camera, "the eye is on the target");
      view.camera = c;
    }
    if (!screenshot.empty()) {
      const double t = parse_number_list(screenshot[0], 1, "--screenshot")[0];
      if (t < 0) throw DataError("--screenshot", screenshot[0], "the time must be >= 0");
      if (!view.record_dir.empty()) throw DataError("--screenshot", "", "give --screenshot or --record, not both");
      probe_writable(screenshot[1], "--screenshot");
      view.screenshot_time = t;
      view.screenshot_path = screenshot[1];
    }
    if (!(view.record_fps > 0) || view.record_fps > 240)
      throw DataError("--record-fps", "", fmt::format("must be in (0, 240], got {}", view.record_fps));
    if (!replay.empty()) {
      reject(app, {"--trace", "--report", "--svg"}, "only for a live run, not with --replay");
      view.replay = viewer::read_trace(replay);
      if (view.screenshot_time && *view.screenshot_time > view.replay->end_time())
        throw DataError("--screenshot", screenshot[0],
                        fmt::format("the trace ends at {:.3f} s", view.replay->end_time()));
    } else if (view.screenshot_time && *view.screenshot_time > s.duration) {
      throw DataError("--screenshot", screenshot[0], fmt::format("after the end of the run (--duration {})", s.duration));
    }

    try {
      const auto report = viewer::run_viewer(view, builtin_backends());
      if (report) examples::finish(common, *report);  // report, plot and summary; the viewer's status stays 0
      return 0;
    } catch (const viewer::NoDisplayError& e) {
      std::fprintf(stderr, "soccerbiped-view: %s\n", e.what());
      return 1;
    }
  });
}
