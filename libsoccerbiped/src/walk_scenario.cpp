#include "soccerbiped/walk_scenario.hpp"

#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "soccerbiped/character_loader.hpp"
#include "soccerbiped/data_error.hpp"
#include "soccerbiped/fall_detector.hpp"
#include "soccerbiped/heading.hpp"
#include "soccerbiped/walk_controller_loader.hpp"

namespace soccerbiped {
namespace {

void validate(const WalkScenario& s) {
  if (!(s.dt > 0) || !std::isfinite(s.dt)) throw DataError("scenario", "dt", fmt::format("must be > 0, got {}", s.dt));
  if (!(s.duration > 0) || !std::isfinite(s.duration))
    throw DataError("scenario", "duration", fmt::format("must be > 0, got {}", s.duration));
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const Push& p = s.pushes[i];
    if (!std::isfinite(p.start) || p.start < 0 || !(p.duration > 0) || !std::isfinite(p.duration) ||
        !p.force_W.allFinite())
      throw DataError("scenario", fmt::format("pushes/{}", i),
                      "start must be >= 0, duration > 0 and the force finite");
  }
  if (s.speed && (!std::isfinite(*s.speed) || *s.speed < 0 || *s.speed > 3))
    throw DataError("scenario", "speed", fmt::format("must be in [0, 3] m/s, got {}", *s.speed));
  if (!std::isfinite(s.command.heading)) throw DataError("scenario", "heading", "must be finite");
  if (!(s.gain_scale > 0) || !std::isfinite(s.gain_scale))
    throw DataError("scenario", "gain_scale", fmt::format("must be > 0, got {}", s.gain_scale));
}

std::string detail_read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

double ScenarioReport::mean_speed_along(double heading, double t0, double t1) const {
  const WalkSample* a = nullptr;
  const WalkSample* b = nullptr;
  for (const WalkSample& s : samples) {
    if (!a && s.time >= t0) a = &s;
    if (s.time <= t1) b = &s;
  }
  if (!a || !b || b->time <= a->time) return 0.0;
  const Eigen::Vector3d dir(std::cos(heading), std::sin(heading), 0.0);
  return (b->p_WCom - a->p_WCom).dot(dir) / (b->time - a->time);
}

ScenarioReport run_walk_scenario(const WalkScenario& sc, const BackendRegistry& backends) {
  validate(sc);
  const CharacterModel& model = sc.character.bodies.empty() ? default_character() : sc.character;
  WalkControllerDef def = sc.controller ? *sc.controller : default_walk_controller(model);
  for (JointGainsDef& g : def.joint_gains) {
    g.gains.kp *= sc.gain_scale;
    g.gains.kd *= sc.gain_scale;
  }
  def.root_gains.gains.kp *= sc.gain_scale;
  def.root_gains.gains.kd *= sc.gain_scale;
  if (sc.fel) def.fel.enabled = *sc.fel;
  WorldConfig config = sc.world;
  config.seed = sc.seed;

  auto world = backends.create(sc.backend, config);
  CharacterPose pose = model.default_pose;
  pose.v_W = sc.initial_velocity_W;
  const CharacterId id = world->add_character(model, pose);
  WalkCommand command = sc.command;
  command.speed = sc.speed ? *sc.speed : def.steering.default_speed;
  WalkController controller(model, std::move(def), sc.dt);

  if (!sc.fel_load_path.empty()) {
    if (!controller.def().fel.enabled) throw DataError("--fel-load", sc.fel_load_path, "feedback error learning is off");
    controller.fel().load_json(detail_read(sc.fel_load_path), sc.fel_load_path);
  }
  int torso = model.body_index("torso");
  if (torso < 0) torso = model.root;

  ScenarioReport r;
  r.scenario = sc.name;
  r.backend = sc.backend;
  r.seed = sc.seed;
  r.dt = sc.dt;
  r.warnings = controller.warnings();

  std::ofstream trace;
  if (!sc.trace_path.empty()) {
    trace.open(sc.trace_path);
    if (!trace) throw DataError("--trace", sc.trace_path, "cannot open file for writing");
    trace << "time,com_x,com_y,com_z,vcom_x,vcom_y,vcom_z,heading,heading_ref,stance,phase,pelvis_z,"
             "grf_left_z,grf_right_z\n";
  }

  CharacterState state;
  state.resize_for(model);
  world->read_character_state(id, &state);
  r.biped_start = state.p_WCom;
  std::vector<Eigen::Vector3d> tau(model.joints.size(), Eigen::Vector3d::Zero());
  const auto n_steps = static_cast<std::int64_t>(std::llround(sc.duration / sc.dt));
  const std::int64_t sample_every = std::max<std::int64_t>(1, std::llround(0.1 / sc.dt));
  const std::int64_t trace_every = std::max<std::int64_t>(1, std::llround(0.005 / sc.dt));
  int last_steps_taken = 0;
  double tracking_sum = 0.0;
  std::int64_t tracking_n = 0;
  std::size_t next_heading = 0, next_speed = 0, next_footstep = 0, next_lateral = 0;
  bool plan_started = false;

  const auto wall_start = std::chrono::steady_clock::now();
  for (std::int64_t i = 0; i < n_steps; ++i) {
    const double t = static_cast<double>(i) * sc.dt;
    while (next_heading < sc.headings.size() && sc.headings[next_heading].time <= t)
      command.heading = sc.headings[next_heading++].heading;
    while (next_speed < sc.speeds.size() && sc.speeds[next_speed].time <= t)
      command.speed = sc.speeds[next_speed++].speed;
    while (next_lateral < sc.lateral_speeds.size() && sc.lateral_speeds[next_lateral].time <= t)
      command.lateral_speed = sc.lateral_speeds[next_lateral++].lateral_speed;

    if (!plan_started && !sc.footstep_plan.empty() && t >= sc.footstep_plan_start && controller.phase() < 0.05 &&
        controller.steps_taken() > 0) {
      plan_started = true;  // begin at the start of a step
    }
    if (plan_started) {
      if (next_footstep < sc.footstep_plan.size()) {
        const Eigen::Vector2d& f = sc.footstep_plan[next_footstep];
        const double outward = controller.stance() == Side::kLeft ? -1.0 : 1.0;  // swing side
        command.footstep_C = Eigen::Vector2d(f.x(), outward * f.y());
      } else {
        command.footstep_C.reset();
      }
    }
    controller.compute(state, command, tau.data());
    world->add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    for (const Push& p : sc.pushes)
      if (t >= p.start && t < p.start + p.duration) world->add_body_force(id, torso, p.force_W);
    world->step(sc.dt);
    world->read_character_state(id, &state);
    if (t >= sc.tracking_window_start) {
      tracking_sum += controller.tracking_error_sq();
      ++tracking_n;
    }

    if (controller.steps_taken() != last_steps_taken) {
      last_steps_taken = controller.steps_taken();
      r.footsteps.push_back({world->time(), static_cast<int>(controller.stance()), controller.last_footstep_W(),
                             controller.last_footstep_target_W()});
      if (plan_started && next_footstep < sc.footstep_plan.size()) ++next_footstep;
    }
    if (i % sample_every == 0)
      r.samples.push_back({world->time(), state.p_WCom, state.v_WCom, heading_of(state.bodies[model.root].q_WB)});
    if (trace.is_open() && i % trace_every == 0) {
      trace << fmt::format("{:.4f},{:.5f},{:.5f},{:.5f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.1f},{:.1f}\n",
                           world->time(), state.p_WCom.x(), state.p_WCom.y(), state.p_WCom.z(),
                           state.v_WCom.x(), state.v_WCom.y(), state.v_WCom.z(),
                           heading_of(state.bodies[model.root].q_WB), controller.heading_reference(),
                           controller.stance() == Side::kLeft ? "L" : "R", controller.phase(),
                           state.bodies[model.root].p_WB.z(), state.foot_grf_W[0].z(), state.foot_grf_W[1].z());
    }
    const FallCheck fall = check_fall(model, state);
    if (fall.fell && !r.fell) {
      r.fell = true;
      r.fall_time = world->time();
      r.fall_reason = fall.reason;
      if (sc.stop_on_fall) break;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  r.sim_time = world->time();
  r.steps = world->steps();
  r.wall_time = wall;
  r.real_time_factor = wall > 0 ? r.sim_time / wall : 0.0;
  r.biped_end = state.p_WCom;
  const Eigen::Vector3d travel = r.biped_end - r.biped_start;
  r.distance = travel.head<2>().norm();
  r.mean_speed = r.sim_time > 0 ? r.distance / r.sim_time : 0.0;
  r.steps_taken = controller.steps_taken();
  r.final_heading = heading_of(state.bodies[model.root].q_WB);
  r.tracking_error_rms = tracking_n > 0 ? std::sqrt(tracking_sum / tracking_n) : 0.0;
  r.success = !r.fell;
  if (!sc.fel_save_path.empty()) {
    std::ofstream out(sc.fel_save_path);
    if (!out) throw DataError("--fel-save", sc.fel_save_path, "cannot open file for writing");
    out << controller.fel().to_json() << "\n";
  }
  return r;
}

std::string report_to_json(const ScenarioReport& r) {
  nlohmann::json j;
  j["schema"] = "soccerbiped.report/1";
  j["scenario"] = r.scenario;
  j["backend"] = r.backend;
  j["seed"] = r.seed;
  j["dt"] = r.dt;
  j["sim_time"] = r.sim_time;
  j["wall_time"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["steps"] = r.steps;
  j["success"] = r.success;
  j["fell"] = r.fell;
  j["fall_time"] = r.fall_time ? nlohmann::json(*r.fall_time) : nlohmann::json(nullptr);
  j["fall_reason"] = r.fall_reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.fall_reason);
  j["biped"] = {{"start", vec(r.biped_start)},
                {"end", vec(r.biped_end)},
                {"distance", r.distance},
                {"mean_speed", r.mean_speed},
                {"steps_taken", r.steps_taken},
                {"final_heading", r.final_heading},
                {"tracking_error_rms", r.tracking_error_rms}};
  j["ball"] = nullptr;
  j["goal"] = nullptr;
  j["warnings"] = r.warnings;
  return j.dump(2);
}

}  // namespace soccerbiped
