#pragma once
// The viewer's three ways to run: in a window (interactive), one screenshot,
// or a recording of PNG frames; each over a live scenario run or a replayed
// trace. It draws and forwards the user's events (pushes, balls, resets) to
// the ScenarioRun; it decides nothing about the biped.

#include <optional>
#include <string>

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/sim/report.hpp"
#include "trace_replay.hpp"
#include "view_camera.hpp"

namespace soccerbiped::viewer {

struct ViewerOptions {
  Scenario scenario;              ///< what to run (a replay uses its goal and character to draw)
  std::optional<Trace> replay;        ///< play this trace instead of running
  int width = 1280, height = 720;     ///< image size [px]
  /// Multisampling; -1: 4 offscreen, none in a window (Mesa's software
  /// rasteriser draws 4x multisampled frames three times slower).
  int samples = -1;
  bool vsync = true;
  std::optional<ViewCamera> camera;   ///< fixed camera; empty: follow the biped
  bool ghost = true, forces = true;
  bool quit_at_end = false;           ///< window: close when the run (or trace) ends
  std::optional<double> screenshot_time;  ///< [s]
  std::string screenshot_path;
  std::string record_dir;             ///< PNG frames; empty: no recording
  double record_fps = 30.0;           ///< frames per simulated second
};

/// The keys and mouse, for --help and the window's start.
extern const char* const kViewerKeys;

/// Runs the viewer. Returns the live run's report (empty for a replay).
/// Throws DataError for bad input found on the way (an unwritable frame
/// directory) and NoDisplayError when there is no OpenGL.
std::optional<ScenarioReport> run_viewer(const ViewerOptions& options, const BackendRegistry& backends);

}  // namespace soccerbiped::viewer
