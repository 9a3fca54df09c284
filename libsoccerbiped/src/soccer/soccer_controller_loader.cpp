#include "soccerbiped/soccer/soccer_controller_loader.hpp"

#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

extern const char* const kDribbleJson;
extern const char* const kKickJson;

namespace {

using detail::JsonNode;
using nlohmann::json;

// What a number must be.
enum class Check { kAny, kPositive, kNonNegative, kUnit };

// One field of a section: its key, where it goes, and what it must be. The
// tables below are the schema: reading, writing and completeness use them.
template <typename Def>
struct Field {
  const char* key;
  std::variant<double Def::*, bool Def::*, int Def::*, Eigen::Vector2d Def::*, GainScale Def::*> member;
  Check check = Check::kAny;
  int min_int = 0;  // for integers
};

template <typename Def>
using Fields = std::vector<Field<Def>>;

const Fields<ApproachDef>& approach_fields() {
  using A = ApproachDef;
  using C = Check;
  static const Fields<A> f{
      {"speed", &A::speed, C::kPositive}, {"near_speed", &A::near_speed, C::kPositive},
      {"near_distance", &A::near_distance, C::kNonNegative}, {"lane_offset", &A::lane_offset},
      {"behind_distance", &A::behind_distance, C::kPositive}, {"side_clearance", &A::side_clearance, C::kPositive},
      {"on_line_tolerance", &A::on_line_tolerance, C::kPositive},
      {"tolerance_growth", &A::tolerance_growth, C::kNonNegative},
      {"behind_margin", &A::behind_margin, C::kNonNegative}, {"behind_slope", &A::behind_slope, C::kNonNegative},
      {"behind_deadband", &A::behind_deadband, C::kNonNegative},
      {"facing_tolerance", &A::facing_tolerance, C::kPositive},
      {"aligned_behind", &A::aligned_behind, C::kNonNegative},
      {"max_cross_speed", &A::max_cross_speed, C::kPositive},
      {"lateral_gain", &A::lateral_gain, C::kNonNegative},
      {"max_lateral_speed", &A::max_lateral_speed, C::kNonNegative},
      {"lateral_damping", &A::lateral_damping, C::kNonNegative}, {"heading_gain", &A::heading_gain, C::kNonNegative},
      {"max_heading_offset", &A::max_heading_offset, C::kNonNegative},
      {"steer_lookahead", &A::steer_lookahead, C::kNonNegative}, {"steer_gain", &A::steer_gain, C::kNonNegative},
      {"max_steer_offset", &A::max_steer_offset, C::kNonNegative},
      {"pass_behind", &A::pass_behind, C::kNonNegative}, {"avoid_ahead", &A::avoid_ahead, C::kNonNegative},
      {"avoid_width", &A::avoid_width, C::kNonNegative}, {"avoid_turn", &A::avoid_turn, C::kNonNegative},
      {"intercept_speed", &A::intercept_speed, C::kPositive}, {"turn_slow", &A::turn_slow},
      {"turn_speed", &A::turn_speed, C::kNonNegative}, {"stop_distance", &A::stop_distance, C::kNonNegative},
      {"stop_cross_error", &A::stop_cross_error, C::kPositive},
      {"stop_lateral_speed", &A::stop_lateral_speed, C::kNonNegative},
      {"stop_behind", &A::stop_behind, C::kNonNegative}, {"stop_max_cross", &A::stop_max_cross, C::kPositive}};
  return f;
}

const Fields<DribbleDef>& dribble_fields() {
  using D = DribbleDef;
  using C = Check;
  static const Fields<D> f{
      {"speed", &D::speed, C::kPositive}, {"tap", &D::tap}, {"kick_taps", &D::kick_taps},
      {"tap_strength", &D::tap_strength, C::kNonNegative}, {"tap_window", &D::tap_window},
      {"tap_lateral_window", &D::tap_lateral_window, C::kPositive},
      {"tap_duration_scale", &D::tap_duration_scale, C::kPositive},
      {"tap_aim_gain", &D::tap_aim_gain, C::kNonNegative}, {"tap_aim_limit", &D::tap_aim_limit, C::kNonNegative},
      {"boost_scale", &D::boost_scale, C::kPositive}, {"boost_time", &D::boost_time, C::kNonNegative},
      {"lost_distance", &D::lost_distance, C::kPositive}, {"aim_in_mouth", &D::aim_in_mouth},
      {"aim_margin", &D::aim_margin, C::kNonNegative}, {"aim_angle_margin", &D::aim_angle_margin, C::kNonNegative},
      {"finish_distance", &D::finish_distance, C::kNonNegative}};
  return f;
}

const Fields<FootstepDribbleDef>& footstep_dribble_fields() {
  using F = FootstepDribbleDef;
  using C = Check;
  static const Fields<F> f{
      {"enabled", &F::enabled}, {"speed", &F::speed, C::kPositive}, {"entry_steps", &F::entry_steps, C::kAny, 0},
      {"step_length_range", &F::step_length_range}, {"max_touch_length", &F::max_touch_length, C::kPositive},
      {"max_length_change", &F::max_length_change, C::kPositive}, {"start_step", &F::start_step, C::kNonNegative},
      {"step_width", &F::step_width, C::kPositive}, {"width_range", &F::width_range},
      {"max_width_change", &F::max_width_change, C::kPositive}, {"max_turn", &F::max_turn, C::kNonNegative},
      {"foot_heel", &F::foot_heel, C::kNonNegative}, {"foot_toe", &F::foot_toe, C::kNonNegative},
      {"foot_half_width", &F::foot_half_width, C::kNonNegative},
      {"foot_clearance", &F::foot_clearance, C::kNonNegative},
      {"contact_offset", &F::contact_offset, C::kPositive}, {"touch_height", &F::touch_height, C::kPositive},
      {"landing_offset", &F::landing_offset, C::kPositive}, {"landing_follow", &F::landing_follow, C::kNonNegative},
      {"touch_share", &F::touch_share, C::kUnit}, {"launch_gain", &F::launch_gain, C::kPositive},
      {"launch_offset", &F::launch_offset}, {"slide_time", &F::slide_time, C::kNonNegative},
      {"rolling_share", &F::rolling_share, C::kUnit}, {"rolling_offset", &F::rolling_offset},
      {"toe_speed_range", &F::toe_speed_range}, {"travel_strides", &F::travel_strides, C::kPositive},
      {"stride_share", &F::stride_share, C::kPositive},
      {"travel_correction", &F::travel_correction, C::kNonNegative},
      {"travel_correction_near", &F::travel_correction_near, C::kNonNegative},
      {"max_direction", &F::max_direction, C::kNonNegative},
      {"line_behind", &F::line_behind, C::kNonNegative}, {"line_tolerance", &F::line_tolerance, C::kNonNegative}, {"line_growth", &F::line_growth, C::kNonNegative},
      {"facing_tolerance", &F::facing_tolerance, C::kPositive}, {"line_keep", &F::line_keep, C::kPositive},
      {"soften_to_fit", &F::soften_to_fit}, {"touch_fit", &F::touch_fit, C::kNonNegative},
      {"fallback_within_bounds", &F::fallback_within_bounds}, {"line_steer", &F::line_steer, C::kNonNegative},
      {"max_line_steer", &F::max_line_steer, C::kNonNegative}, {"line_back", &F::line_back, C::kNonNegative},
      {"line_turn_slow", &F::line_turn_slow, C::kNonNegative},
      {"slide_deceleration", &F::slide_deceleration, C::kNonNegative},
      {"behind_distance", &F::behind_distance, C::kPositive}, {"side_pass", &F::side_pass, C::kPositive},
      {"side_pass_switch", &F::side_pass_switch, C::kNonNegative},
      {"side_pass_clearance", &F::side_pass_clearance, C::kNonNegative},
      {"arrive_distance", &F::arrive_distance, C::kPositive}, {"turn_in_place", &F::turn_in_place, C::kPositive},
      {"spot_turn", &F::spot_turn, C::kNonNegative}, {"spot_length", &F::spot_length, C::kNonNegative},
      {"turn_resume", &F::turn_resume, C::kNonNegative},
      {"round_distance", &F::round_distance, C::kNonNegative}, {"round_back", &F::round_back, C::kNonNegative},
      {"round_side_length", &F::round_side_length, C::kNonNegative}, {"round_width_range", &F::round_width_range},
      {"round_behind", &F::round_behind, C::kNonNegative},
      {"shot_distance", &F::shot_distance, C::kNonNegative}, {"shot_extra", &F::shot_extra, C::kNonNegative},
      {"touch_boost_scale", &F::touch_boost_scale, C::kPositive},
      {"touch_boost_time", &F::touch_boost_time, C::kNonNegative}};
  return f;
}

const Fields<FootstepKickDef>& footstep_kick_fields() {
  using F = FootstepKickDef;
  using C = Check;
  static const Fields<F> f{{"enabled", &F::enabled},
                           {"goal_extra", &F::goal_extra, C::kNonNegative},
                           {"max_length", &F::max_length, C::kPositive},
                           {"touch_fit", &F::touch_fit, C::kNonNegative},
                           {"wind_up_back", &F::wind_up_back},
                           {"wind_up_height", &F::wind_up_height, C::kPositive},
                           {"wind_up_time", &F::wind_up_time, C::kNonNegative},
                           {"max_off_aim", &F::max_off_aim, C::kNonNegative}};
  return f;
}

const Fields<KickDef>& kick_fields() {
  using K = KickDef;
  using C = Check;
  static const Fields<K> f{
      {"approach_speed", &K::approach_speed, C::kPositive}, {"slow_distance", &K::slow_distance, C::kNonNegative},
      {"window", &K::window}, {"lateral_window", &K::lateral_window, C::kPositive},
      {"max_ball_speed", &K::max_ball_speed, C::kPositive}, {"duration_scale", &K::duration_scale, C::kPositive},
      {"hip_bump", &K::hip_bump}, {"hip_bump_phase", &K::hip_bump_phase, C::kUnit},
      {"hip_bump_width", &K::hip_bump_width, C::kPositive}, {"knee_bump", &K::knee_bump},
      {"knee_bump_phase", &K::knee_bump_phase, C::kUnit}, {"knee_bump_width", &K::knee_bump_width, C::kPositive},
      {"knee_snap_phase", &K::knee_snap_phase, C::kUnit}, {"knee_snap_max", &K::knee_snap_max},
      {"kick_knee_gain_scale", &K::kick_knee_gain_scale}, {"aim_gain", &K::aim_gain, C::kNonNegative},
      {"aim_limit", &K::aim_limit, C::kNonNegative}, {"aim_lead", &K::aim_lead, C::kNonNegative},
      {"strike_offset_per_rad", &K::strike_offset_per_rad, C::kNonNegative},
      {"max_strike_offset", &K::max_strike_offset, C::kNonNegative}, {"inward_launch_bias", &K::inward_launch_bias},
      {"stride_scale_range", &K::stride_scale_range}, {"stride_horizon", &K::stride_horizon, C::kNonNegative},
      {"paced_step_weight", &K::paced_step_weight, C::kUnit}, {"paced_step_range", &K::paced_step_range},
      {"step_length_range", &K::step_length_range}, {"step_length_rate", &K::step_length_rate, C::kUnit},
      {"initial_step_length", &K::initial_step_length, C::kPositive},
      {"post_hip_gain_scale", &K::post_hip_gain_scale}, {"post_knee_gain_scale", &K::post_knee_gain_scale},
      {"post_kick_steps", &K::post_kick_steps, C::kAny, 0}, {"attempts", &K::attempts, C::kAny, 1},
      {"rekick_ball_speed", &K::rekick_ball_speed, C::kNonNegative},
      {"max_cross_error", &K::max_cross_error, C::kPositive},
      {"max_heading_error", &K::max_heading_error, C::kPositive},
      {"goal_distance_factor", &K::goal_distance_factor, C::kPositive},
      {"reference_speed", &K::reference_speed, C::kPositive},
      {"distance_speed_gain", &K::distance_speed_gain, C::kNonNegative}};
  return f;
}

double checked_number(const JsonNode& v, Check check) {
  switch (check) {
    case Check::kPositive: return v.positive();
    case Check::kNonNegative: return v.non_negative();
    case Check::kUnit: {
      const double x = v.number();
      if (x < 0.0 || x > 1.0) v.fail(fmt::format("must be in [0, 1], got {}", x));
      return x;
    }
    case Check::kAny: break;
  }
  return v.number();
}

template <typename Def>
void read_field(const JsonNode& v, const Field<Def>& f, Def* def) {
  if (auto m = std::get_if<double Def::*>(&f.member)) {
    def->**m = checked_number(v, f.check);
  } else if (auto m = std::get_if<bool Def::*>(&f.member)) {
    def->**m = v.boolean();
  } else if (auto m = std::get_if<int Def::*>(&f.member)) {
    def->**m = v.integer();
    if (def->**m < f.min_int) v.fail(fmt::format("must be >= {}", f.min_int));
  } else if (auto m = std::get_if<Eigen::Vector2d Def::*>(&f.member)) {
    // [lower, upper], both >= 0
    v.array_size(2);
    const double a = v.at(std::size_t{0}).non_negative(), b = v.at(std::size_t{1}).non_negative();
    if (a >= b) v.fail(fmt::format("lower {} >= upper {}", a, b));
    def->**m = {a, b};
  } else if (auto m = std::get_if<GainScale Def::*>(&f.member)) {
    // [on kp, on kd], both >= 0
    v.array_size(2);
    (def->**m).kp = v.at(std::size_t{0}).non_negative();
    (def->**m).kd = v.at(std::size_t{1}).non_negative();
  }
}

// Reads every field the node has; names in `missing` those it lacks.
template <typename Def>
void read_fields(const JsonNode& n, const Fields<Def>& fields, Def* def, std::vector<std::string>* missing) {
  n.require_object();
  for (const Field<Def>& f : fields) {
    if (n.has(f.key)) read_field(n.at(f.key), f, def);
    else if (missing) missing->push_back(n.path() + "/" + f.key);
  }
}

template <typename Def>
json write_fields(const Def& def, const Fields<Def>& fields) {
  json out = json::object();
  for (const Field<Def>& f : fields) {
    std::visit(
        [&](auto m) {
          using T = std::decay_t<decltype(def.*m)>;
          if constexpr (std::is_same_v<T, Eigen::Vector2d>) out[f.key] = {(def.*m).x(), (def.*m).y()};
          else if constexpr (std::is_same_v<T, GainScale>) out[f.key] = {(def.*m).kp, (def.*m).kd};
          else out[f.key] = def.*m;
        },
        f.member);
  }
  return out;
}

void read_leg(const JsonNode& n, KickDef* k, std::vector<std::string>* missing) {
  if (!n.has("leg")) {
    if (missing) missing->push_back(n.path() + "/leg");
    return;
  }
  const JsonNode v = n.at("leg");
  const std::string leg = v.string();
  if (leg == "left") k->leg = KickLeg::kLeft;
  else if (leg == "right") k->leg = KickLeg::kRight;
  else if (leg == "auto") k->leg = KickLeg::kAuto;
  else v.fail(fmt::format("expected \"left\", \"right\" or \"auto\", got \"{}\"", leg));
}

void read_strength_table(const JsonNode& n, KickDef* k, std::vector<std::string>* missing) {
  if (!n.has("strength_by_distance")) {
    if (missing) missing->push_back(n.path() + "/strength_by_distance");
    return;
  }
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

void read_travel_table(const JsonNode& n, FootstepKickDef* k, std::vector<std::string>* missing) {
  if (!n.has("travel_by_toe_speed")) {
    if (missing) missing->push_back(n.path() + "/travel_by_toe_speed");
    return;
  }
  const JsonNode t = n.at("travel_by_toe_speed");
  const std::size_t count = t.array_size();
  if (count < 2) t.fail("must have at least two [toe speed, travel] points");
  k->travel_by_toe_speed.clear();
  for (std::size_t i = 0; i < count; ++i) {
    const JsonNode p = t.at(i);
    p.array_size(2);
    const double speed = p.at(std::size_t{0}).positive();
    const double travel = p.at(std::size_t{1}).positive();
    if (!k->travel_by_toe_speed.empty() &&
        (speed <= k->travel_by_toe_speed.back().x() || travel <= k->travel_by_toe_speed.back().y()))
      p.fail("toe speeds and travels must both increase");
    k->travel_by_toe_speed.emplace_back(speed, travel);
  }
}

const char* leg_name(KickLeg leg) {
  switch (leg) {
    case KickLeg::kLeft: return "left";
    case KickLeg::kRight: return "right";
    case KickLeg::kAuto: return "auto";
  }
  return "auto";
}

}  // namespace

SoccerControllerDef parse_soccer_controller(const std::string& json_text, const std::string& source,
                                            std::vector<std::string>* missing) {
  const nlohmann::json doc = parse_json_text(json_text, source);
  detail::ReadLog log;
  const JsonNode root(doc, "", source, &log);
  root.require_object();
  const std::string schema = root.at("schema").string();
  if (schema != "soccerbiped.soccer/1")
    root.at("schema").fail(fmt::format("expected \"soccerbiped.soccer/1\", got \"{}\"", schema));
  SoccerControllerDef def;
  def.source = source;
  def.name = root.has("name") ? root.at("name").string() : source;
  if (root.has("approach")) {
    const JsonNode a = root.at("approach");
    read_fields(a, approach_fields(), &def.approach, missing);
    if (def.approach.speed > 3.0) a.at("speed").fail(fmt::format("must be <= 3 m/s, got {}", def.approach.speed));
  }
  if (root.has("dribble")) read_fields(root.at("dribble"), dribble_fields(), &def.dribble, missing);
  // Optional: a skill without it dribbles on the walk's own steps.
  if (root.has("footstep_dribble"))
    read_fields(root.at("footstep_dribble"), footstep_dribble_fields(), &def.footstep_dribble, missing);
  if (root.has("footstep_kick")) {
    const JsonNode k = root.at("footstep_kick");
    read_fields(k, footstep_kick_fields(), &def.footstep_kick, missing);
    read_travel_table(k, &def.footstep_kick, missing);
  }
  if (root.has("kick")) {
    const JsonNode k = root.at("kick");
    read_fields(k, kick_fields(), &def.kick, missing);
    read_leg(k, &def.kick, missing);
    read_strength_table(k, &def.kick, missing);
  }
  log.reject_unread(doc, source);
  return def;
}

std::string soccer_controller_to_json(const SoccerControllerDef& def) {
  json kick = write_fields(def.kick, kick_fields());
  kick["leg"] = leg_name(def.kick.leg);
  json table = json::array();
  for (const Eigen::Vector2d& p : def.kick.strength_by_distance) table.push_back({p.x(), p.y()});
  kick["strength_by_distance"] = std::move(table);
  json footstep_kick = write_fields(def.footstep_kick, footstep_kick_fields());
  json travel = json::array();
  for (const Eigen::Vector2d& p : def.footstep_kick.travel_by_toe_speed) travel.push_back({p.x(), p.y()});
  footstep_kick["travel_by_toe_speed"] = std::move(travel);
  const json doc{{"schema", "soccerbiped.soccer/1"},
                 {"name", def.name},
                 {"approach", write_fields(def.approach, approach_fields())},
                 {"dribble", write_fields(def.dribble, dribble_fields())},
                 {"footstep_dribble", write_fields(def.footstep_dribble, footstep_dribble_fields())},
                 {"footstep_kick", std::move(footstep_kick)},
                 {"kick", std::move(kick)}};
  return doc.dump(2);
}

SoccerControllerDef load_soccer_controller_file(const std::string& path) {
  return parse_soccer_controller(detail::read_text_file(path), detail::file_label(path));
}

SoccerControllerDef default_dribble_controller() { return parse_soccer_controller(kDribbleJson, "dribble.json"); }
SoccerControllerDef default_kick_controller() { return parse_soccer_controller(kKickJson, "kick.json"); }
const std::string& default_dribble_controller_json() {
  static const std::string text(kDribbleJson);
  return text;
}
const std::string& default_kick_controller_json() {
  static const std::string text(kKickJson);
  return text;
}

}  // namespace soccerbiped
