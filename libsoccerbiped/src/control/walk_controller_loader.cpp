#include "soccerbiped/control/walk_controller_loader.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

extern const char* const kWalkJson;
extern const char* const kWalk4StateJson;
extern const char* const kWalkCapturePointJson;

namespace {

using detail::JsonNode;
constexpr const char* kSchema = "soccerbiped.controller/1";

double optional_number(const JsonNode& n, const char* key, double fallback) {
  return n.has(key) ? n.at(key).number() : fallback;
}

CatmullRomCurve read_curve(const JsonNode& node) {
  const std::size_t n = node.array_size();
  if (n == 0) node.fail("a curve needs at least one knot [phase, value]");
  std::vector<std::pair<double, double>> knots;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode k = node.at(i);
    k.array_size(2);
    const double t = k.at(std::size_t{0}).number();
    const double v = k.at(1).number();
    if (i > 0 && !(t > knots.back().first))
      k.fail(fmt::format("knot phases must increase: {} after {}", t, knots.back().first));
    knots.emplace_back(t, v);
  }
  return CatmullRomCurve(std::move(knots));
}

JointGainsDef read_gains(const JsonNode& node, const JointGainsDef& base) {
  JointGainsDef g = base;
  node.require_object();
  if (node.has("kp")) g.gains.kp = node.at("kp").non_negative();
  if (node.has("kd")) g.gains.kd = node.at("kd").non_negative();
  if (node.has("scale")) {
    g.scale = node.at("scale").vec3();
    for (int k = 0; k < 3; ++k)
      if (g.scale[k] < 0) node.at("scale").fail("scales must be >= 0");
  }
  return g;
}

BalanceFeedbackDef read_feedback(const JsonNode& node) {
  BalanceFeedbackDef f;
  const std::string plane = node.at("plane").string();
  if (plane == "sagittal") f.plane = BalanceFeedbackDef::Plane::kSagittal;
  else if (plane == "coronal") f.plane = BalanceFeedbackDef::Plane::kCoronal;
  else node.at("plane").fail(fmt::format("unknown plane '{}' (expected sagittal or coronal)", plane));
  f.cd = node.at("cd").number();
  f.cv = node.at("cv").number();
  if (node.has("relative_to_desired_velocity"))
    f.relative_to_desired_velocity = node.at("relative_to_desired_velocity").boolean();
  if (node.has("d_limit")) f.d_limit = node.at("d_limit").positive();
  if (node.has("v_limit")) f.v_limit = node.at("v_limit").positive();
  return f;
}

TrajectoryDef read_trajectory(const JsonNode& node) {
  TrajectoryDef t;
  t.joint = node.at("joint").string();
  if (node.has("frame")) {
    const std::string frame = node.at("frame").string();
    if (frame == "parent") t.frame = TrajectoryDef::Frame::kParent;
    else if (frame == "character") t.frame = TrajectoryDef::Frame::kCharacter;
    else node.at("frame").fail(fmt::format("unknown frame '{}' (expected parent or character)", frame));
  }
  const JsonNode comps = node.at("components");
  const std::size_t n = comps.array_size();
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode c = comps.at(i);
    ComponentDef comp;
    comp.axis = c.at("axis").unit_vec3();
    comp.angle = read_curve(c.at("angle"));
    if (c.has("mirror")) comp.mirror = c.at("mirror").boolean();
    if (c.has("feedback")) comp.feedback = read_feedback(c.at("feedback"));
    t.components.push_back(std::move(comp));
  }
  if (node.has("strength")) t.strength = read_curve(node.at("strength"));
  return t;
}

Side read_side(const JsonNode& node) {
  const std::string s = node.string();
  if (s == "left") return Side::kLeft;
  if (s == "right") return Side::kRight;
  node.fail(fmt::format("unknown side '{}' (expected left or right)", s));
}

void read_pd_mode(const JsonNode& root, WalkControllerDef* def) {
  if (!root.has("pd_mode")) return;
  const std::string mode = root.at("pd_mode").string();
  if (mode == "explicit") def->pd_mode = PdMode::kExplicit;
  else if (mode == "stable") def->pd_mode = PdMode::kStable;
  else root.at("pd_mode").fail(fmt::format("unknown PD mode '{}' (expected explicit or stable)", mode));
}

// Gains: a default, the root, and per joint; "*Name" means lName and rName.
void read_all_gains(const JsonNode& gains, const CharacterModel& model, WalkControllerDef* def) {
  JointGainsDef base = gains.has("default") ? read_gains(gains.at("default"), JointGainsDef{}) : JointGainsDef{};
  def->joint_gains.assign(model.joints.size(), base);
  if (gains.has("root")) def->root_gains = read_gains(gains.at("root"), def->root_gains);
  if (!gains.has("joints")) return;
  const JsonNode joints = gains.at("joints");
  joints.require_object();
  for (auto it = joints.raw().begin(); it != joints.raw().end(); ++it) {
    const JsonNode g = joints.at(it.key().c_str());
    std::vector<std::string> names;
    if (!it.key().empty() && it.key()[0] == '*') names = {"l" + it.key().substr(1), "r" + it.key().substr(1)};
    else names = {it.key()};
    for (const std::string& name : names) {
      const int j = model.joint_index(name);
      if (j < 0) g.fail(fmt::format("unknown joint '{}' in character '{}'", name, model.name));
      def->joint_gains[j] = read_gains(g, base);
    }
  }
}

void read_steering(const JsonNode& s, SteeringDef* st) {
  st->default_speed = optional_number(s, "default_speed", st->default_speed);
  st->speed_gain = optional_number(s, "speed_gain", st->speed_gain);
  st->speed_correction_limit = optional_number(s, "speed_correction_limit", st->speed_correction_limit);
  st->lateral_gain = optional_number(s, "lateral_gain", st->lateral_gain);
  st->lateral_correction_limit = optional_number(s, "lateral_correction_limit", st->lateral_correction_limit);
  st->heading_rate = optional_number(s, "heading_rate", st->heading_rate);
  st->swing_frame_lead = optional_number(s, "swing_frame_lead", st->swing_frame_lead);
  if (st->heading_rate <= 0) s.at("heading_rate").fail("must be > 0");
  if (!s.has("schedule")) return;
  const JsonNode sched = s.at("schedule");
  const std::size_t n = sched.array_size();
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode p = sched.at(i);
    SpeedPoint pt;
    pt.speed = p.at("speed").number();
    pt.duration_scale = p.at("duration_scale").positive();
    pt.v_des = p.at("v_des").number();
    if (i > 0 && !(pt.speed > st->schedule.back().speed)) p.at("speed").fail("schedule speeds must increase");
    st->schedule.push_back(pt);
  }
}

void read_balance(const JsonNode& b, WalkControllerDef* def) {
  const std::string name = b.string();
  if (name == "simbicon") def->balance = BalanceStrategyKind::kSimbicon;
  else if (name == "capture-point") def->balance = BalanceStrategyKind::kCapturePoint;
  else b.fail(fmt::format("unknown balance strategy '{}' (expected simbicon or capture-point)", name));
}

void read_footstep(const JsonNode& f, FootstepDef* fs) {
  if (f.has("time_scale")) {
    const JsonNode r = f.at("time_scale");
    r.array_size(2);
    fs->time_scale_min = r.at(std::size_t{0}).positive();
    fs->time_scale_max = r.at(std::size_t{1}).positive();
    if (!(fs->time_scale_min <= 1.0 && fs->time_scale_max >= 1.0))
      r.fail(fmt::format("must contain 1, got [{}, {}]", fs->time_scale_min, fs->time_scale_max));
  }
  for (auto [key, value] : {std::pair{"length_rate", &fs->length_rate}, {"length_bias_limit", &fs->length_bias_limit},
                            {"width_gain", &fs->width_gain}, {"width_bias_limit", &fs->width_bias_limit}}) {
    *value = optional_number(f, key, *value);
    if (*value < 0.0 || *value > 1.0) f.at(key).fail(fmt::format("must be in [0, 1], got {}", *value));
  }
}

// [lower, upper] with lower < upper.
void read_range(const JsonNode& n, const char* key, Eigen::Vector2d* out) {
  if (!n.has(key)) return;
  const JsonNode v = n.at(key);
  v.array_size(2);
  const double a = v.at(std::size_t{0}).number(), b = v.at(std::size_t{1}).number();
  if (!(a < b)) v.fail(fmt::format("lower {} >= upper {}", a, b));
  *out = {a, b};
}

void read_gain_scale(const JsonNode& n, const char* key, GainScale* out) {
  if (!n.has(key)) return;
  const JsonNode v = n.at(key);
  v.array_size(2);
  out->kp = v.at(std::size_t{0}).non_negative();
  out->kd = v.at(std::size_t{1}).non_negative();
}

void read_capture_point(const JsonNode& n, CapturePointDef* c) {
  n.require_object();
  for (auto [key, value] :
       {std::pair{"com_height", &c->com_height}, {"gravity", &c->gravity},
        {"step_time_min", &c->step_time_min}, {"step_time_max", &c->step_time_max}, {"step_width", &c->step_width},
        {"weight_footstep", &c->weight_footstep}, {"weight_time", &c->weight_time},
        {"weight_offset", &c->weight_offset}, {"weight_footstep_lateral", &c->weight_footstep_lateral},
        {"yield_error", &c->yield_error},
        {"model_outlier", &c->model_outlier}, {"free_weight_footstep", &c->free_weight_footstep},
        {"clearance", &c->clearance}, {"plan_speed", &c->plan_speed}, {"touch_run", &c->touch_run},
        {"touch_share", &c->touch_share}, {"touch_follow", &c->touch_follow},
        {"touch_landing", &c->touch_landing}, {"touch_acceleration", &c->touch_acceleration},
        {"touch_descent", &c->touch_descent},
        {"plan_deceleration", &c->plan_deceleration}, {"reach_fraction", &c->reach_fraction},
        {"clearance_shape", &c->clearance_shape}, {"ankle_height", &c->ankle_height}})
    if (n.has(key)) *value = n.at(key).positive();
  for (auto [key, value] :
       {std::pair{"max_length_change", &c->max_length_change}, {"cop_y_limit", &c->cop_y_limit},
        {"model_rate", &c->model_rate}, {"model_limit", &c->model_limit},
        {"impact_gain", &c->impact_gain}, {"impact_length", &c->impact_length},
        {"impact_lateral", &c->impact_lateral}, {"impact_window", &c->impact_window},
        {"impact_rate", &c->impact_rate},
        {"torso_roll_gain", &c->torso_roll_gain}, {"torso_roll_limit", &c->torso_roll_limit},
        {"torso_roll_rate", &c->torso_roll_rate}, {"contact_force", &c->contact_force},
        {"stance_knee_rate", &c->stance_knee_rate},
        {"touchdown_depth", &c->touchdown_depth}})
    if (n.has(key)) *value = n.at(key).non_negative();
  if (n.has("cop_nominal_x")) c->cop_nominal_x = n.at("cop_nominal_x").number();
  read_range(n, "length_range", &c->length_range);
  read_range(n, "width_range", &c->width_range);
  read_range(n, "cop_x_range", &c->cop_x_range);
  read_gain_scale(n, "swing_hip_gain_scale", &c->swing_hip_gain_scale);
  read_gain_scale(n, "swing_knee_gain_scale", &c->swing_knee_gain_scale);
  if (n.has("velocity_feedforward")) c->velocity_feedforward = n.at("velocity_feedforward").boolean();
  if (n.has("gravity_feedforward")) c->gravity_feedforward = n.at("gravity_feedforward").boolean();
  if (n.has("impact_in_free_walk")) c->impact_in_free_walk = n.at("impact_in_free_walk").boolean();
  if (n.has("turn_preview")) c->turn_preview = n.at("turn_preview").boolean();
  if (n.has("cop_within_sole")) c->cop_within_sole = n.at("cop_within_sole").boolean();
  if (n.has("cop_load_floor")) {
    c->cop_load_floor = n.at("cop_load_floor").non_negative();
    if (c->cop_load_floor > 1.0) n.at("cop_load_floor").fail("is a share of the weight: must be in [0, 1]");
  }
  if (!(c->step_time_min <= c->step_time_max))
    n.fail(fmt::format("needs step_time_min <= step_time_max, got {} / {}", c->step_time_min, c->step_time_max));
  if (c->reach_fraction > 1.0) n.at("reach_fraction").fail("must be in (0, 1]");
}

// A number of the fel section that must pass `ok`, else `message`.
template <typename Ok>
void read_checked(const JsonNode& f, const char* key, double* out, Ok ok, const char* message) {
  if (!f.has(key)) return;
  *out = f.at(key).number();
  if (!ok(*out)) f.at(key).fail(message);
}

void read_fel(const JsonNode& f, FelDef* fel) {
  if (f.has("enabled")) fel->enabled = f.at("enabled").boolean();
  if (f.has("bins")) {
    fel->bins = f.at("bins").integer();
    if (fel->bins < 20 || fel->bins > 1000) f.at("bins").fail(fmt::format("must be in [20, 1000], got {}", fel->bins));
  }
  if (f.has("learn_swing_leg")) fel->learn_swing_leg = f.at("learn_swing_leg").boolean();
  read_checked(f, "min_gravity_ratio", &fel->min_gravity_ratio, [](double v) { return v >= 0 && std::isfinite(v); },
               "must be a finite number >= 0");
  read_checked(f, "rate", &fel->rate, [](double v) { return v > 0 && v <= 1; }, "must be in (0, 1]");
  read_checked(f, "max_heading_error", &fel->max_heading_error, [](double v) { return v > 0 && v <= M_PI; },
               "must be in (0, pi] rad");
  if (f.has("ball_aware")) fel->ball_aware = f.at("ball_aware").boolean();
  if (f.has("learn_torso")) fel->learn_torso = f.at("learn_torso").boolean();
  read_checked(f, "impact_window", &fel->impact_window, [](double v) { return v > 0 && v <= 2; },
               "must be in (0, 2] s");
}

GaitStateDef read_state(const JsonNode& s, std::string* next_name) {
  GaitStateDef gs;
  gs.name = s.at("name").string();
  gs.duration = s.at("duration").positive();
  const std::string transition = s.at("transition").string();
  if (transition == "time") gs.transition = GaitStateDef::Transition::kTime;
  else if (transition == "foot_contact") gs.transition = GaitStateDef::Transition::kFootContact;
  else s.at("transition").fail(fmt::format("unknown transition '{}' (expected time or foot_contact)", transition));
  if (s.has("min_phase")) {
    gs.min_phase = s.at("min_phase").number();
    if (gs.min_phase < 0 || gs.min_phase >= 1) s.at("min_phase").fail("must be in [0, 1)");
  }
  const std::string stance = s.at("stance").string();
  if (stance == "reverse") gs.stance = GaitStateDef::StanceRule::kReverse;
  else if (stance == "same") gs.stance = GaitStateDef::StanceRule::kSame;
  else if (stance == "left") gs.stance = GaitStateDef::StanceRule::kLeft;
  else if (stance == "right") gs.stance = GaitStateDef::StanceRule::kRight;
  else s.at("stance").fail(fmt::format("unknown stance rule '{}' (expected reverse, same, left or right)", stance));
  *next_name = s.at("next").string();
  const JsonNode trajs = s.at("trajectories");
  const std::size_t nt = trajs.array_size();
  for (std::size_t t = 0; t < nt; ++t) gs.trajectories.push_back(read_trajectory(trajs.at(t)));
  return gs;
}

// The states, linked by name, and where the walk starts.
void read_states(const JsonNode& root, WalkControllerDef* def) {
  const JsonNode states = root.at("states");
  const std::size_t ns = states.array_size();
  if (ns == 0) states.fail("a controller needs at least one state");
  std::vector<std::string> next_names(ns);
  for (std::size_t i = 0; i < ns; ++i) def->states.push_back(read_state(states.at(i), &next_names[i]));
  auto state_index = [&](const std::string& name) {
    for (std::size_t i = 0; i < def->states.size(); ++i)
      if (def->states[i].name == name) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t i = 0; i < ns; ++i) {
    def->states[i].next = state_index(next_names[i]);
    if (def->states[i].next < 0) states.at(i).at("next").fail(fmt::format("unknown state '{}'", next_names[i]));
  }
  if (!root.has("start")) return;
  const JsonNode start = root.at("start");
  if (start.has("state")) {
    const std::string name = start.at("state").string();
    def->start_state = state_index(name);
    if (def->start_state < 0) start.at("state").fail(fmt::format("unknown state '{}'", name));
  }
  if (start.has("stance")) def->start_stance = read_side(start.at("stance"));
}

WalkControllerDef parse_document(const nlohmann::json& doc, const std::string& source,
                                 const CharacterModel& model) {
  detail::ReadLog log;
  const JsonNode root(doc, "", source, &log);
  root.require_object();
  const std::string schema = root.at("schema").string();
  if (schema != kSchema)
    root.at("schema").fail(fmt::format("unsupported schema '{}' (expected '{}')", schema, kSchema));
  WalkControllerDef def;
  def.source = source;
  def.name = root.at("name").string();
  read_pd_mode(root, &def);
  if (root.has("contact_force")) def.contact_force = root.at("contact_force").positive();
  if (root.has("sole_twist_radius")) def.sole_twist_radius = root.at("sole_twist_radius").non_negative();
  read_all_gains(root.at("gains"), model, &def);
  if (root.has("steering")) read_steering(root.at("steering"), &def.steering);
  if (root.has("balance")) read_balance(root.at("balance"), &def);
  if (root.has("footstep")) read_footstep(root.at("footstep"), &def.footstep);
  if (root.has("capture_point")) read_capture_point(root.at("capture_point"), &def.capture_point);
  if (root.has("fel")) read_fel(root.at("fel"), &def.fel);
  read_states(root, &def);
  log.reject_unread(doc, source);
  return def;
}

}  // namespace

WalkControllerDef parse_walk_controller(const std::string& json_text, const std::string& source,
                                        const CharacterModel& model) {
  return parse_document(parse_json_text(json_text, source), source, model);
}

WalkControllerDef load_walk_controller_file(const std::string& path, const CharacterModel& model) {
  return parse_walk_controller(detail::read_text_file(path), detail::file_label(path), model);
}

const std::string& default_walk_controller_json() {
  static const std::string text(kWalkJson);
  return text;
}

const std::string& four_state_walk_controller_json() {
  static const std::string text(kWalk4StateJson);
  return text;
}

WalkControllerDef default_walk_controller(const CharacterModel& model) {
  return parse_walk_controller(default_walk_controller_json(), "walk.json", model);
}

const std::string& capture_point_walk_controller_json() {
  static const std::string text(kWalkCapturePointJson);
  return text;
}

WalkControllerDef capture_point_walk_controller(const CharacterModel& model) {
  return parse_walk_controller(capture_point_walk_controller_json(), "walk_capture_point.json", model);
}

}  // namespace soccerbiped
