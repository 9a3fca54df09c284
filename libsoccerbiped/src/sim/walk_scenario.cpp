#include "soccerbiped/sim/walk_scenario.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "soccerbiped/sim/scenario_run.hpp"

namespace soccerbiped {
namespace {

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
  ScenarioRun run(sc, backends);
  while (!run.finished()) run.step();
  return run.report();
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
  j["simulation_error"] = r.simulation_error ? nlohmann::json(*r.simulation_error) : nlohmann::json(nullptr);
  j["biped"] = {{"start", vec(r.biped_start)},
                {"end", vec(r.biped_end)},
                {"distance", r.distance},
                {"mean_speed", r.mean_speed},
                {"steps_taken", r.steps_taken},
                {"final_heading", r.final_heading},
                {"tracking_error_rms", r.tracking_error_rms}};
  nlohmann::json requested = nlohmann::json::array();
  for (const Footstep& f : r.footsteps) {
    if (!f.target_W) continue;
    const Eigen::Vector3d miss = f.p_W - *f.target_W;
    requested.push_back({{"time", f.time},
                         {"side", f.side == 0 ? "left" : "right"},
                         {"target", vec(*f.target_W)},
                         {"landed", vec(f.p_W)},
                         {"horizontal_error", std::hypot(miss.x(), miss.y())}});
  }
  j["requested_footsteps"] = std::move(requested);
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  if (r.ball) {
    const BallReport& b = *r.ball;
    j["ball"] = {{"start", vec(b.start)},
                 {"end", vec(b.end)},
                 {"max_speed", b.max_speed},
                 {"touches", b.touches},
                 {"first_touch_time", opt(b.first_touch_time)},
                 {"max_distance_from_com", b.max_distance_from_com},
                 {"mean_speed_after_first_touch", b.mean_speed_after_first_touch},
                 {"distance_travelled", b.distance_travelled}};
  } else {
    j["ball"] = nullptr;
  }
  if (r.goal) {
    j["goal"] = {{"scored", r.goal->scored},
                 {"time", opt(r.goal->time)},
                 {"crossing", r.goal->crossing ? vec(*r.goal->crossing) : nlohmann::json(nullptr)},
                 {"lateral_miss", opt(r.goal->lateral_miss)}};
  } else {
    j["goal"] = nullptr;
  }
  if (r.kick) {
    const KickReport& k = *r.kick;
    j["kick"] = {{"time", k.time},
                 {"ball_speed", k.ball_speed},
                 {"foot_speed", k.foot_speed},
                 {"strength", k.strength},
                 {"com_speed", k.com_speed},
                 {"leg", k.leg},
                 {"strike_point", {{"offset", k.strike_point.offset},
                                   {"point", {k.strike_point.p_W.x(), k.strike_point.p_W.y()}},
                                   {"measured_offset", k.contact_offset}}},
                 {"launch_direction", k.launch_direction},
                 {"toe_yaw", k.toe_yaw},
                 {"toe_motion_direction", k.toe_motion_direction},
                 {"rest_distance", opt(k.rest_distance)},
                 {"commanded_distance", opt(k.commanded_distance)},
                 {"walking_after", k.walking_after},
                 {"attempt", k.attempt}};
  } else {
    j["kick"] = nullptr;
  }
  nlohmann::json launches = nlohmann::json::array();
  for (const TapReport& t : r.tap_launches)
    launches.push_back({{"time", t.time},
                        {"com_speed", t.com_speed},
                        {"strength", t.strength},
                        {"ball_speed", t.ball_speed},
                        {"launch_direction", t.launch_direction}});
  j["task"] = {{"re_approaches", r.re_approaches}, {"taps", r.taps}, {"tap_launches", std::move(launches)}};
  j["warnings"] = r.warnings;
  return j.dump(2);
}

}  // namespace soccerbiped
