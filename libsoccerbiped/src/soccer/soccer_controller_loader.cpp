#include "soccerbiped/soccer/soccer_controller_loader.hpp"

#include <fmt/format.h>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

extern const char* const kDribbleJson;
extern const char* const kKickJson;

namespace {

using detail::JsonNode;

// Optional members: absent keeps the default; present must be valid.
void positive(const JsonNode& n, const char* key, double* out) {
  if (n.has(key)) *out = n.at(key).positive();
}
void non_negative(const JsonNode& n, const char* key, double* out) {
  if (n.has(key)) *out = n.at(key).non_negative();
}
void number(const JsonNode& n, const char* key, double* out) {
  if (n.has(key)) *out = n.at(key).number();
}
void unit_interval(const JsonNode& n, const char* key, double* out) {
  if (!n.has(key)) return;
  const JsonNode v = n.at(key);
  *out = v.number();
  if (*out < 0.0 || *out > 1.0) v.fail(fmt::format("must be in [0, 1], got {}", *out));
}
void range(const JsonNode& n, const char* key, Eigen::Vector2d* out) {
  if (!n.has(key)) return;
  const JsonNode v = n.at(key);
  v.array_size(2);
  const double a = v.at(std::size_t{0}).non_negative(), b = v.at(std::size_t{1}).non_negative();
  if (a >= b) v.fail(fmt::format("lower {} >= upper {}", a, b));
  *out = {a, b};
}
// [kp scale, kd scale], each >= 0.
void gain_scale(const JsonNode& n, const char* key, GainScale* out) {
  if (!n.has(key)) return;
  const JsonNode v = n.at(key);
  v.array_size(2);
  out->kp = v.at(std::size_t{0}).non_negative();
  out->kd = v.at(std::size_t{1}).non_negative();
}

void read_approach(const JsonNode& n, ApproachDef* a) {
  n.require_object();
  if (n.has("mode")) {
    const JsonNode v = n.at("mode");
    a->mode = v.string();
    if (a->mode != "line" && a->mode != "pursuit")
      v.fail(fmt::format("expected \"line\" or \"pursuit\", got \"{}\"", a->mode));
  }
  positive(n, "speed", &a->speed);
  positive(n, "near_speed", &a->near_speed);
  non_negative(n, "near_distance", &a->near_distance);
  number(n, "lane_offset", &a->lane_offset);
  positive(n, "behind_distance", &a->behind_distance);
  positive(n, "side_clearance", &a->side_clearance);
  positive(n, "on_line_tolerance", &a->on_line_tolerance);
  non_negative(n, "lateral_gain", &a->lateral_gain);
  non_negative(n, "max_lateral_speed", &a->max_lateral_speed);
  non_negative(n, "lateral_damping", &a->lateral_damping);
  non_negative(n, "heading_gain", &a->heading_gain);
  non_negative(n, "max_heading_offset", &a->max_heading_offset);
  positive(n, "intercept_speed", &a->intercept_speed);
  range(n, "turn_slow", &a->turn_slow);
  non_negative(n, "turn_speed", &a->turn_speed);
  non_negative(n, "stop_distance", &a->stop_distance);
  positive(n, "stop_cross_error", &a->stop_cross_error);
  non_negative(n, "stop_lateral_speed", &a->stop_lateral_speed);
  if (a->speed > 3.0) n.at("speed").fail(fmt::format("must be <= 3 m/s, got {}", a->speed));
}

void read_dribble(const JsonNode& n, DribbleDef* d) {
  n.require_object();
  positive(n, "speed", &d->speed);
  if (n.has("tap")) d->tap = n.at("tap").boolean();
  if (n.has("kick_taps")) d->kick_taps = n.at("kick_taps").boolean();
  non_negative(n, "tap_strength", &d->tap_strength);
  range(n, "tap_window", &d->tap_window);
  positive(n, "tap_lateral_window", &d->tap_lateral_window);
  positive(n, "tap_duration_scale", &d->tap_duration_scale);
  non_negative(n, "tap_aim_gain", &d->tap_aim_gain);
  non_negative(n, "tap_aim_limit", &d->tap_aim_limit);
  positive(n, "boost_scale", &d->boost_scale);
  non_negative(n, "boost_time", &d->boost_time);
  positive(n, "lost_distance", &d->lost_distance);
  if (n.has("aim_in_mouth")) d->aim_in_mouth = n.at("aim_in_mouth").boolean();
  non_negative(n, "aim_margin", &d->aim_margin);
  non_negative(n, "aim_angle_margin", &d->aim_angle_margin);
  non_negative(n, "finish_distance", &d->finish_distance);
}

void read_kick(const JsonNode& n, KickDef* k) {
  n.require_object();
  if (n.has("leg")) {
    const JsonNode v = n.at("leg");
    k->leg = v.string();
    if (k->leg != "left" && k->leg != "right" && k->leg != "auto")
      v.fail(fmt::format("expected \"left\", \"right\" or \"auto\", got \"{}\"", k->leg));
  }
  positive(n, "approach_speed", &k->approach_speed);
  non_negative(n, "slow_distance", &k->slow_distance);
  range(n, "window", &k->window);
  positive(n, "lateral_window", &k->lateral_window);
  positive(n, "duration_scale", &k->duration_scale);
  number(n, "hip_bump", &k->hip_bump);
  unit_interval(n, "hip_bump_phase", &k->hip_bump_phase);
  positive(n, "hip_bump_width", &k->hip_bump_width);
  number(n, "knee_bump", &k->knee_bump);
  unit_interval(n, "knee_bump_phase", &k->knee_bump_phase);
  positive(n, "knee_bump_width", &k->knee_bump_width);
  unit_interval(n, "knee_snap_phase", &k->knee_snap_phase);
  number(n, "knee_snap_max", &k->knee_snap_max);
  gain_scale(n, "kick_knee_gain_scale", &k->kick_knee_gain_scale);
  non_negative(n, "aim_gain", &k->aim_gain);
  non_negative(n, "aim_limit", &k->aim_limit);
  non_negative(n, "aim_lead", &k->aim_lead);
  non_negative(n, "strike_offset_per_rad", &k->strike_offset_per_rad);
  non_negative(n, "max_strike_offset", &k->max_strike_offset);
  number(n, "inward_launch_bias", &k->inward_launch_bias);
  unit_interval(n, "paced_step_weight", &k->paced_step_weight);
  gain_scale(n, "post_hip_gain_scale", &k->post_hip_gain_scale);
  gain_scale(n, "post_knee_gain_scale", &k->post_knee_gain_scale);
  if (n.has("post_kick_steps")) {
    const JsonNode v = n.at("post_kick_steps");
    k->post_kick_steps = v.integer();
    if (k->post_kick_steps < 0) v.fail("must be >= 0");
  }
  if (n.has("attempts")) {
    const JsonNode v = n.at("attempts");
    k->attempts = v.integer();
    if (k->attempts < 1) v.fail("must be >= 1");
  }
  positive(n, "max_cross_error", &k->max_cross_error);
  positive(n, "max_heading_error", &k->max_heading_error);
  positive(n, "goal_distance_factor", &k->goal_distance_factor);
  positive(n, "reference_speed", &k->reference_speed);
  non_negative(n, "distance_speed_gain", &k->distance_speed_gain);
  if (n.has("strength_by_distance")) {
    const JsonNode t = n.at("strength_by_distance");
    const std::size_t count = t.array_size();
    if (count == 0) t.fail("must have at least one [distance, strength] point");
    k->strength_by_distance.clear();
    for (std::size_t i = 0; i < count; ++i) {
      const JsonNode p = t.at(i);
      p.array_size(2);
      const double dist = p.at(std::size_t{0}).positive();
      const double strength = p.at(std::size_t{1}).non_negative();
      if (strength > 1.5) p.fail(fmt::format("strength must be <= 1.5, got {}", strength));
      if (!k->strength_by_distance.empty() && dist <= k->strength_by_distance.back().x())
        p.fail("distances must increase");
      k->strength_by_distance.emplace_back(dist, strength);
    }
  }
}

}  // namespace

SoccerControllerDef parse_soccer_controller(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json_text(json_text, source);
  detail::ReadLog log;
  const JsonNode root(doc, "", source, &log);
  root.require_object();
  const std::string schema = root.at("schema").string();
  if (schema != "soccerbiped.soccer/1")
    root.at("schema").fail(fmt::format("expected \"soccerbiped.soccer/1\", got \"{}\"", schema));
  SoccerControllerDef def;
  def.source = source;
  def.name = root.has("name") ? root.at("name").string() : source;
  if (root.has("approach")) read_approach(root.at("approach"), &def.approach);
  if (root.has("dribble")) read_dribble(root.at("dribble"), &def.dribble);
  if (root.has("kick")) read_kick(root.at("kick"), &def.kick);
  log.reject_unread(doc, source);
  return def;
}

SoccerControllerDef load_soccer_controller_file(const std::string& path) {
  return parse_soccer_controller(detail::read_text_file(path), detail::file_label(path));
}

SoccerControllerDef default_dribble_controller() { return parse_soccer_controller(kDribbleJson, "dribble.json"); }
SoccerControllerDef default_kick_controller() { return parse_soccer_controller(kKickJson, "kick.json"); }

}  // namespace soccerbiped
