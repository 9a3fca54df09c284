#include "soccerbiped/sim/report_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace soccerbiped {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json biped_json(const ScenarioReport& r) {
  return {{"start", vec(r.biped_start)},
          {"end", vec(r.biped_end)},
          {"distance", r.distance},
          {"mean_speed", r.mean_speed},
          {"steps_taken", r.steps_taken},
          {"final_heading", r.final_heading},
          {"tracking_error_rms", r.tracking_error_rms}};
}

json requested_footsteps_json(const std::vector<Footstep>& footsteps) {
  json requested = json::array();
  for (const Footstep& f : footsteps) {
    if (!f.target_W) continue;
    const Eigen::Vector3d miss = f.p_W - *f.target_W;
    requested.push_back({{"time", f.time},
                         {"side", f.side == 0 ? "left" : "right"},
                         {"target", vec(*f.target_W)},
                         {"landed", vec(f.p_W)},
                         {"horizontal_error", std::hypot(miss.x(), miss.y())}});
  }
  return requested;
}

json ball_json(const std::optional<BallReport>& ball) {
  if (!ball) return nullptr;
  const BallReport& b = *ball;
  return {{"start", vec(b.start)},
          {"end", vec(b.end)},
          {"max_speed", b.max_speed},
          {"touches", b.touches},
          {"first_touch_time", opt(b.first_touch_time)},
          {"max_distance_from_com", b.max_distance_from_com},
          {"mean_speed_after_first_touch", b.mean_speed_after_first_touch},
          {"distance_travelled", b.distance_travelled}};
}

json goal_json(const std::optional<GoalReport>& goal) {
  if (!goal) return nullptr;
  return {{"scored", goal->scored},
          {"time", opt(goal->time)},
          {"crossing", goal->crossing ? vec(*goal->crossing) : json(nullptr)},
          {"lateral_miss", opt(goal->lateral_miss)}};
}

json kick_json(const std::optional<KickRecord>& kick) {
  if (!kick) return nullptr;
  const KickRecord& k = *kick;
  return {{"time", k.contact_time.value_or(0.0)},
          {"ball_speed", k.ball_speed},
          {"foot_speed", k.foot_speed},
          {"strength", k.strength},
          {"com_speed", k.com_speed},
          {"leg", k.leg == Side::kLeft ? "left" : "right"},
          {"strike_point", {{"offset", k.strike.offset},
                            {"point", {k.strike.p_W.x(), k.strike.p_W.y()}},
                            {"measured_offset", k.contact_offset}}},
          {"launch_direction", k.launch_direction},
          {"toe_yaw", k.toe_yaw},
          {"toe_motion_direction", k.toe_motion_direction},
          {"rest_distance", opt(k.rest_distance)},
          {"commanded_distance", opt(k.commanded_distance)},
          {"walking_after", k.walking_after},
          {"attempt", k.attempt}};
}

json task_json(const ScenarioReport& r) {
  json launches = json::array();
  for (const KickRecord& t : r.tap_launches)
    launches.push_back({{"time", t.contact_time.value_or(0.0)},
                        {"com_speed", t.com_speed},
                        {"strength", t.strength},
                        {"foot_speed", t.foot_speed},
                        {"ball_speed", t.ball_speed},
                        {"launch_direction", t.launch_direction}});
  json unplanned = json::array();
  for (const BallContact& c : r.unplanned_contacts)
    unplanned.push_back({{"time", c.time},
                         {"leg", c.leg == Side::kLeft ? "left" : "right"},
                         {"foot_speed", c.foot_speed},
                         {"ball", {c.p_WBall.x(), c.p_WBall.y()}}});
  return {{"re_approaches", r.re_approaches},
          {"taps", r.taps},
          {"tap_launches", std::move(launches)},
          {"unplanned_contacts", std::move(unplanned)}};
}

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

namespace {

json report_tree(const ScenarioReport& r) {
  json j;
  j["schema"] = "soccerbiped.report/1";
  j["scenario"] = r.scenario;
  j["backend"] = r.backend;
  j["contact"] = r.contact;
  j["seed"] = r.seed;
  j["dt"] = r.dt;
  j["sim_time"] = r.sim_time;
  j["wall_time"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["steps"] = r.steps;
  j["success"] = r.success;
  j["fell"] = r.fell;
  j["fall_time"] = opt(r.fall_time);
  j["fall_reason"] = r.fall_reason.empty() ? json(nullptr) : json(r.fall_reason);
  j["simulation_error"] = r.simulation_error ? json(*r.simulation_error) : json(nullptr);
  j["biped"] = biped_json(r);
  j["requested_footsteps"] = requested_footsteps_json(r.footsteps);
  j["ball"] = ball_json(r.ball);
  j["goal"] = goal_json(r.goal);
  j["kick"] = kick_json(r.kick);
  j["task"] = task_json(r);
  j["warnings"] = r.warnings;
  return j;
}

// Depth first, in document order: the JSON pointer of every number that is
// NaN or infinite (JSON has no such numbers; dump() writes them as null).
void collect_non_finite(const json& value, const std::string& path, std::vector<std::string>* out) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) out->push_back(path.empty() ? "/" : path);
  if (value.is_object())
    for (auto it = value.begin(); it != value.end(); ++it) collect_non_finite(*it, path + "/" + it.key(), out);
  if (value.is_array())
    for (std::size_t i = 0; i < value.size(); ++i) collect_non_finite(value[i], path + "/" + std::to_string(i), out);
}

}  // namespace

std::string report_to_json(const ScenarioReport& r) {
  json j = report_tree(r);
  // A null where a number belongs must not pass unexplained.
  std::vector<std::string> non_finite;
  collect_non_finite(j, "", &non_finite);
  for (const std::string& where : non_finite)
    j["warnings"].push_back("non-finite number at " + where + " (written as null)");
  return j.dump(2);
}

std::vector<std::string> non_finite_numbers(const ScenarioReport& r) {
  std::vector<std::string> out;
  collect_non_finite(report_tree(r), "", &out);
  return out;
}

}  // namespace soccerbiped
