#include "viewer_app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include "gl_window.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/sim/scenario_run.hpp"

namespace soccerbiped::viewer {

const char* const kViewerKeys =
    "Keys: Space pause/resume, N step 1/60 s (paused), T step one physics tick (paused),\n"
    "  1 real time, 2 slow motion x0.25, 3 slow motion x0.1,\n"
    "  arrow keys push the torso (300 N for 0.2 s; up = forward along the biped's heading),\n"
    "  B release a ball 1 m in front of the biped, left click release a ball at the clicked ground point,\n"
    "  left drag orbit the camera, scroll zoom, R reset, G ghost (target pose) on/off,\n"
    "  F foot force arrows on/off, P save a screenshot (soccerbiped-view-T.png), Q or Esc quit.\n";

namespace {

constexpr double kPushForce = 300.0;      // [N]
constexpr double kPushDuration = 0.2;     // [s]
constexpr double kBallAhead = 1.0;        // B puts the ball this far ahead of the COM [m]
constexpr double kBallClearance = 0.35;   // nearer the COM a ball would start inside the biped [m]
constexpr double kClickSlop = 4.0;        // a press that moves less is a click, not a drag [px]

/// What a frame is drawn from: a live run or a trace.
class Source {
 public:
  virtual ~Source() = default;
  virtual double time() const = 0;
  virtual double end_time() const = 0;
  virtual bool finished() const = 0;
  virtual double tick() const = 0;
  virtual void advance_to(double time) = 0;
  virtual void step_tick() = 0;
  virtual void reset() = 0;
  virtual Scene scene(const SceneOptions& options) = 0;
  virtual const CharacterModel& model() const = 0;
  /// Events; a replay cannot take them and says why.
  virtual std::string push(const Eigen::Vector2d& direction_C) = 0;
  virtual std::string release_ball_ahead() = 0;
  virtual std::string release_ball_at(const Eigen::Vector2d& p_W) = 0;
};

class Simulation final : public Source {
 public:
  Simulation(const Scenario& scenario, const BackendRegistry& backends) : scenario_(scenario), backends_(backends) {
    reset();
  }
  double time() const override { return run_->time(); }
  double end_time() const override { return scenario_.duration; }
  bool finished() const override { return run_->finished(); }
  double tick() const override { return scenario_.dt; }
  void advance_to(double t) override { advance_run_to(*run_, t); }
  void step_tick() override { run_->step(); }
  void reset() override {
    run_.reset();  // closes its trace before the new run reopens it
    run_ = std::make_unique<ScenarioRun>(scenario_, backends_);
    pushes_.clear();
  }
  Scene scene(const SceneOptions& o) override { return scene_from_run(*run_, pushes_, o); }
  const CharacterModel& model() const override { return run_->model(); }

  std::string push(const Eigen::Vector2d& direction_C) override {
    const double heading = heading_of(run_->state().bodies[run_->model().root].q_WB);
    const Eigen::Vector3d f_W = heading_rotation(heading) * Eigen::Vector3d(direction_C.x(), direction_C.y(), 0.0) *
                                kPushForce;
    run_->push(f_W, kPushDuration);
    pushes_.push_back({run_->time(), kPushDuration, f_W});
    return fmt::format("push ({:.0f}, {:.0f}) N for {} s at t = {:.2f} s", f_W.x(), f_W.y(), kPushDuration,
                       run_->time());
  }
  std::string release_ball_ahead() override {
    const double heading = heading_of(run_->state().bodies[run_->model().root].q_WB);
    const Eigen::Vector2d p = run_->state().p_WCom.head<2>() + kBallAhead * Eigen::Vector2d(std::cos(heading),
                                                                                            std::sin(heading));
    return release_ball_at(p);
  }
  std::string release_ball_at(const Eigen::Vector2d& p_W) override {
    if ((p_W - run_->state().p_WCom.head<2>()).norm() < kBallClearance)
      return fmt::format("no ball at ({:.2f}, {:.2f}): inside the biped", p_W.x(), p_W.y());
    BallRelease r;
    r.p_W = p_W;
    run_->release_ball(r);
    return fmt::format("ball released at ({:.2f}, {:.2f}) at t = {:.2f} s", p_W.x(), p_W.y(), run_->time());
  }

  /// The report, after saving the learned tables if the scenario asks to.
  ScenarioReport finish() {
    if (!scenario_.fel_save_path.empty()) run_->save_fel(scenario_.fel_save_path);
    return run_->report();
  }

 private:
  Scenario scenario_;
  const BackendRegistry& backends_;
  std::unique_ptr<ScenarioRun> run_;
  std::vector<Push> pushes_;  // the viewer's own, for the arrows
};

class Replay final : public Source {
 public:
  Replay(const Trace& trace, const Scenario& scenario) : trace_(trace) {
    model_ = scenario.character.bodies.empty() ? default_character() : scenario.character;
    if (scenario.goal) {
      const Eigen::Vector2d toward = scenario.ball ? scenario.ball->p_W : Eigen::Vector2d::Zero();
      goal_.emplace(*scenario.goal, toward);
    }
    reset();
  }
  double time() const override { return t_; }
  double end_time() const override { return trace_.end_time(); }
  bool finished() const override { return t_ >= trace_.end_time(); }
  double tick() const override { return 0.005; }  // the trace's 200 Hz
  void advance_to(double t) override { t_ = std::min(t, trace_.end_time()); }
  void step_tick() override { advance_to(t_ + tick()); }
  void reset() override { t_ = trace_.samples.front().time; }
  Scene scene(const SceneOptions& o) override {
    return scene_from_trace(trace_.at(t_), model_, goal_ ? &*goal_ : nullptr, o);
  }
  const CharacterModel& model() const override { return model_; }
  std::string push(const Eigen::Vector2d&) override { return "a replay takes no pushes"; }
  std::string release_ball_ahead() override { return "a replay takes no balls"; }
  std::string release_ball_at(const Eigen::Vector2d&) override { return "a replay takes no balls"; }

 private:
  Trace trace_;
  CharacterModel model_;
  std::optional<Goal> goal_;
  double t_ = 0.0;
};

// The default follow camera: behind the biped's right, a little above.
constexpr double kAzimuth = -1.9, kElevation = 0.2, kDistance = 4.5;

ViewCamera camera_for(const ViewerOptions& o, const Scene& scene, double azimuth, double elevation, double distance) {
  return o.camera ? *o.camera : follow_camera(scene.follow_W, azimuth, elevation, distance);
}

void render(GlWindow& window, const Renderer& renderer, const Scene& scene, const ViewCamera& camera) {
  window.begin_frame();
  renderer.draw(scene, camera, window.width(), window.height());
}

void take_screenshot(const ViewerOptions& o, Source& source, GlWindow& window, const Renderer& renderer) {
  const double t = *o.screenshot_time;
  source.advance_to(t);
  if (source.time() < t - source.tick())
    std::fprintf(stderr, "soccerbiped-view: the run ended at t = %.3f s, before %.3f s; the screenshot shows its end\n",
                 source.time(), t);
  const Scene scene = source.scene({o.ghost, o.forces});
  render(window, renderer, scene, camera_for(o, scene, kAzimuth, kElevation, kDistance));
  write_png(window.read_pixels(), o.screenshot_path, "--screenshot");
  std::fprintf(stderr, "soccerbiped-view: wrote %s (t = %.3f s, %dx%d)\n", o.screenshot_path.c_str(), source.time(),
               window.width(), window.height());
}

void record(const ViewerOptions& o, Source& source, GlWindow& window, const Renderer& renderer) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double t0 = source.time();
  int frames = 0;
  for (;;) {
    const double t = t0 + frames / o.record_fps;
    if (t > source.end_time() + 1e-9) break;
    source.advance_to(t);
    const Scene scene = source.scene({o.ghost, o.forces});
    render(window, renderer, scene, camera_for(o, scene, kAzimuth, kElevation, kDistance));
    write_png(window.read_pixels(), fmt::format("{}/frame_{:05d}.png", o.record_dir, frames), "--record");
    ++frames;
    if (source.finished()) break;  // the end, a fall or the outcome decided: that was the last frame
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::fprintf(stderr,
               "soccerbiped-view: wrote %d frames (%.0f per simulated second, %.2f s) to %s in %.1f s\n"
               "  as a video: ffmpeg -framerate %.0f -i %s/frame_%%05d.png -pix_fmt yuv420p run.mp4\n",
               frames, o.record_fps, source.time(), o.record_dir.c_str(), wall, o.record_fps,
               o.record_dir.c_str());
}

/// The interactive window: timing, keys and mouse.
class Interactive {
 public:
  Interactive(const ViewerOptions& o, Source& source, GlWindow& window, const Renderer& renderer)
      : o_(o), source_(source), window_(window), renderer_(renderer), ghost_(o.ghost), forces_(o.forces) {
    glfwSetWindowUserPointer(window.handle(), this);
    glfwSetKeyCallback(window.handle(), [](GLFWwindow* w, int key, int, int action, int mods) {
      static_cast<Interactive*>(glfwGetWindowUserPointer(w))->on_key(key, action, mods);
    });
    glfwSetMouseButtonCallback(window.handle(), [](GLFWwindow* w, int button, int action, int) {
      static_cast<Interactive*>(glfwGetWindowUserPointer(w))->on_button(button, action);
    });
    glfwSetCursorPosCallback(window.handle(), [](GLFWwindow* w, double x, double y) {
      static_cast<Interactive*>(glfwGetWindowUserPointer(w))->on_cursor(x, y);
    });
    glfwSetScrollCallback(window.handle(), [](GLFWwindow* w, double, double dy) {
      static_cast<Interactive*>(glfwGetWindowUserPointer(w))->on_scroll(dy);
    });
  }

  void run() {
    std::fputs(kViewerKeys, stderr);
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto last = start;
    double sim_start = source_.time();
    target_ = source_.time();
    long frames = 0;
    double physics_s = 0.0, render_s = 0.0, swap_s = 0.0;  // wall time spent in each
    while (!glfwWindowShouldClose(window_.handle())) {
      const auto now = clock::now();
      const double wall_dt = std::min(0.1, std::chrono::duration<double>(now - last).count());
      last = now;
      if (!paused_ && !source_.finished()) {
        target_ += wall_dt * rate_;
        const auto t0 = clock::now();
        source_.advance_to(target_);
        physics_s += std::chrono::duration<double>(clock::now() - t0).count();
        // Slower than real time (a heavy frame): drop the backlog, do not spiral.
        if (source_.time() < target_ - 0.1) target_ = source_.time();
      }
      const auto r0 = clock::now();
      scene_ = source_.scene({ghost_, forces_});
      camera_ = camera_for(o_, scene_, azimuth_, elevation_, distance_);
      render(window_, renderer_, scene_, camera_);
      if (save_next_) {
        const std::string path = fmt::format("soccerbiped-view-{:.2f}.png", source_.time());
        write_png(window_.read_pixels(), path, "P");
        std::fprintf(stderr, "saved %s\n", path.c_str());
        save_next_ = false;
      }
      glFinish();  // so the drawing time is the drawing's, not the swap's
      const auto s0 = clock::now();
      render_s += std::chrono::duration<double>(s0 - r0).count();
      window_.end_frame();
      swap_s += std::chrono::duration<double>(clock::now() - s0).count();
      ++frames;
      if (frames % 15 == 0)
        window_.set_title(fmt::format("soccerbiped-view  {}{}", scene_.caption,
                                      paused_ ? "  [paused]" : rate_ < 1 ? fmt::format("  [x{}]", rate_) : ""));
      glfwPollEvents();
      if (o_.quit_at_end && source_.finished()) break;
      if (reset_) {
        source_.reset();
        target_ = sim_start = source_.time();
        reset_ = false;
      }
    }
    const double wall = std::chrono::duration<double>(clock::now() - start).count();
    const double sim = source_.time() - sim_start;
    std::fprintf(stderr,
                 "soccerbiped-view: %ld frames in %.2f s of wall time: %.1f fps at %dx%d; %.2f s simulated "
                 "(%.2fx real time); per frame %.1f ms physics, %.1f ms drawing, %.1f ms swapping\n",
                 frames, wall, wall > 0 ? frames / wall : 0.0, window_.width(), window_.height(), sim,
                 wall > 0 ? sim / wall : 0.0, frames ? 1e3 * physics_s / frames : 0.0,
                 frames ? 1e3 * render_s / frames : 0.0, frames ? 1e3 * swap_s / frames : 0.0);
  }

 private:
  void on_key(int key, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto say = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    switch (key) {
      case GLFW_KEY_SPACE: paused_ = !paused_; target_ = source_.time(); break;
      case GLFW_KEY_N:
        if (paused_) source_.advance_to(source_.time() + 1.0 / 60.0);
        break;
      case GLFW_KEY_T:
        if (paused_) source_.step_tick();
        break;
      case GLFW_KEY_1: rate_ = 1.0; break;
      case GLFW_KEY_2: rate_ = 0.25; break;
      case GLFW_KEY_3: rate_ = 0.1; break;
      case GLFW_KEY_UP: say(source_.push({1, 0})); break;
      case GLFW_KEY_DOWN: say(source_.push({-1, 0})); break;
      case GLFW_KEY_LEFT: say(source_.push({0, 1})); break;
      case GLFW_KEY_RIGHT: say(source_.push({0, -1})); break;
      case GLFW_KEY_B: say(source_.release_ball_ahead()); break;
      case GLFW_KEY_R: reset_ = true; break;
      case GLFW_KEY_G: ghost_ = !ghost_; break;
      case GLFW_KEY_F: forces_ = !forces_; break;
      case GLFW_KEY_P: save_next_ = true; break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE); break;
      default: break;
    }
    (void)mods;
  }

  void on_button(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    double x = 0, y = 0;
    glfwGetCursorPos(window_.handle(), &x, &y);
    if (action == GLFW_PRESS) {
      pressed_ = true;
      dragged_ = false;
      press_x_ = last_x_ = x;
      press_y_ = last_y_ = y;
      return;
    }
    if (action == GLFW_RELEASE && pressed_) {
      pressed_ = false;
      if (dragged_) return;
      int w = 0, h = 0;
      window_.window_size(&w, &h);
      const auto p = pixel_on_plane_W(camera_, w, h, x, y, 0.0);
      std::fprintf(stderr, "%s\n", p ? source_.release_ball_at(p->head<2>()).c_str() : "the click missed the ground");
    }
  }

  void on_cursor(double x, double y) {
    if (!pressed_) return;
    if (std::hypot(x - press_x_, y - press_y_) > kClickSlop) dragged_ = true;
    if (dragged_) {
      azimuth_ -= 0.008 * (x - last_x_);
      elevation_ = std::clamp(elevation_ + 0.006 * (y - last_y_), 0.02, 1.45);
    }
    last_x_ = x;
    last_y_ = y;
  }

  void on_scroll(double dy) { distance_ = std::clamp(distance_ * std::pow(0.9, dy), 1.5, 60.0); }

  const ViewerOptions& o_;
  Source& source_;
  GlWindow& window_;
  const Renderer& renderer_;
  Scene scene_;
  ViewCamera camera_;
  bool ghost_, forces_;
  bool paused_ = false, reset_ = false, save_next_ = false;
  double rate_ = 1.0, target_ = 0.0;
  double azimuth_ = kAzimuth, elevation_ = kElevation, distance_ = kDistance;
  bool pressed_ = false, dragged_ = false;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
};

void prepare_record_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw DataError("--record", dir, "cannot create directory: " + ec.message());
  const std::string probe = dir + "/.soccerbiped-view-probe";
  {
    std::ofstream out(probe);
    if (!out) throw DataError("--record", dir, "cannot write files in this directory");
  }
  std::filesystem::remove(probe, ec);
}

}  // namespace

std::optional<ScenarioReport> run_viewer(const ViewerOptions& o, const BackendRegistry& backends) {
  if (!o.record_dir.empty()) prepare_record_dir(o.record_dir);
  std::unique_ptr<Source> source;
  Simulation* simulation = nullptr;
  if (o.replay) {
    source = std::make_unique<Replay>(*o.replay, o.scenario);
  } else {
    auto s = std::make_unique<Simulation>(o.scenario, backends);
    simulation = s.get();
    source = std::move(s);
  }
  const bool headless = o.screenshot_time || !o.record_dir.empty();
  const int samples = o.samples >= 0 ? o.samples : headless ? 4 : 0;
  GlWindow window({o.width, o.height, !headless, samples, o.vsync, "soccerbiped-view"});
  const Renderer renderer(source->model());
  if (o.screenshot_time) {
    take_screenshot(o, *source, window, renderer);
  } else if (!o.record_dir.empty()) {
    record(o, *source, window, renderer);
  } else {
    Interactive(o, *source, window, renderer).run();
  }
  if (simulation) return simulation->finish();
  return std::nullopt;
}

}  // namespace soccerbiped::viewer
