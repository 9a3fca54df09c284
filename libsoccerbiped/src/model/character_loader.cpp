#include "soccerbiped/model/character_loader.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/kinematics.hpp"

namespace soccerbiped {

// Generated from data/characters/biped90.json at build time.
extern const char* const kBiped90Json;
extern const char* const kBiped90HumanFeetJson;

namespace {

using detail::JsonNode;

constexpr const char* kSchema = "soccerbiped.character/1";

// What a rigid body of a character may be: from 0.1 g to 100 t, shapes from
// 0.1 mm to 10 m. Beyond these no engine keeps a stable simulation at the
// library's steps, and such a number is a slip (grams for kilograms, say).
constexpr double kMinMass = 1e-4, kMaxMass = 1e5;            // [kg]
constexpr double kMinInertia = 1e-10, kMaxInertia = 1e5;     // [kg·m²]
constexpr double kMinRadius = 1e-4, kMaxRadius = 10.0;       // [m]
constexpr double kMaxShapeOffset = 10.0;                     // |coordinate| in the body frame [m]
// Where a character may start [m]: far beyond any field, short of positions
// whose arithmetic overflows.
constexpr double kMaxRootOffset = 1e4;
// A penalty contact point must lie in one of its body's shapes: on a box's
// corner or a sphere's lowest point, to this much [m].
constexpr double kContactPointTolerance = 1e-4;

Eigen::Vector3d shape_point(const JsonNode& node) {
  const Eigen::Vector3d p = node.vec3();
  if (p.cwiseAbs().maxCoeff() > kMaxShapeOffset)
    node.fail(fmt::format("a coordinate beyond ±{} m of the body frame", kMaxShapeOffset));
  return p;
}

Shape read_shape(const JsonNode& node) {
  Shape s;
  const std::string type = node.at("type").string();
  if (type == "sphere") {
    s.type = Shape::Type::kSphere;
    s.center_B = shape_point(node.at("center"));
    s.radius = node.at("radius").within(kMinRadius, kMaxRadius, "m");
  } else if (type == "capsule") {
    s.type = Shape::Type::kCapsule;
    s.from_B = shape_point(node.at("from"));
    s.to_B = shape_point(node.at("to"));
    s.radius = node.at("radius").within(kMinRadius, kMaxRadius, "m");
    if ((s.to_B - s.from_B).norm() < 1e-9) node.at("to").fail("capsule end points coincide");
    s.center_B = 0.5 * (s.from_B + s.to_B);
  } else if (type == "box") {
    s.type = Shape::Type::kBox;
    const Eigen::Vector3d lo = shape_point(node.at("min"));
    const Eigen::Vector3d hi = shape_point(node.at("max"));
    for (int k = 0; k < 3; ++k)
      if (!(lo[k] < hi[k]))
        node.at("max").fail(fmt::format("axis {}: min {} >= max {}", k, lo[k], hi[k]));
    s.center_B = 0.5 * (lo + hi);
    s.half_extents = 0.5 * (hi - lo);
  } else {
    node.at("type").fail(fmt::format("unknown shape type '{}' (expected sphere, capsule or box)", type));
  }
  return s;
}

BodyDef read_body(const JsonNode& node) {
  BodyDef b;
  b.name = node.at("name").string();
  if (b.name.empty()) node.at("name").fail("must not be empty");
  b.mass = node.at("mass").within(kMinMass, kMaxMass, "kg");
  const JsonNode inertia = node.at("inertia");
  inertia.array_size(3);
  for (std::size_t k = 0; k < 3; ++k) b.inertia_B[k] = inertia.at(k).within(kMinInertia, kMaxInertia, "kg·m²");
  for (int k = 0; k < 3; ++k) {
    // Principal moments of a real body satisfy the triangle inequality.
    const double others = b.inertia_B[(k + 1) % 3] + b.inertia_B[(k + 2) % 3];
    if (b.inertia_B[k] > others * (1.0 + 1e-9))
      inertia.fail(fmt::format("moment {} = {} exceeds the sum of the other two ({}): not a rigid body",
                               k, b.inertia_B[k], others));
  }
  const JsonNode shapes = node.at("shapes");
  const std::size_t n = shapes.array_size();
  for (std::size_t i = 0; i < n; ++i) b.shapes.push_back(read_shape(shapes.at(i)));
  if (node.has("contact_points")) {
    const JsonNode points = node.at("contact_points");
    const std::size_t np = points.array_size();
    for (std::size_t i = 0; i < np; ++i) {
      const Eigen::Vector3d p_B = points.at(i).vec3();
      const bool inside = std::any_of(b.shapes.begin(), b.shapes.end(), [&](const Shape& s) {
        return shape_contains(s, p_B, kContactPointTolerance);
      });
      if (!inside)
        points.at(i).fail(fmt::format("contact point ({}, {}, {}) lies outside every shape of body '{}'", p_B.x(),
                                      p_B.y(), p_B.z(), b.name));
      b.contact_points_B.push_back(p_B);
    }
  }
  if (node.has("foot")) {
    const std::string side = node.at("foot").string();
    if (side == "left") b.foot = FootSide::kLeft;
    else if (side == "right") b.foot = FootSide::kRight;
    else node.at("foot").fail(fmt::format("unknown foot side '{}' (expected left or right)", side));
  }
  return b;
}

JointDef read_joint(const JsonNode& node, const CharacterModel& model) {
  JointDef j;
  j.name = node.at("name").string();
  if (j.name.empty()) node.at("name").fail("must not be empty");
  const std::string type = node.at("type").string();
  if (type == "ball") j.type = JointType::kBall;
  else if (type == "universal") j.type = JointType::kUniversal;
  else if (type == "hinge") j.type = JointType::kHinge;
  else node.at("type").fail(fmt::format("unknown joint type '{}' (expected ball, universal or hinge)", type));

  const std::string parent = node.at("parent").string();
  j.parent = model.body_index(parent);
  if (j.parent < 0) node.at("parent").fail(fmt::format("unknown parent body '{}'", parent));
  const std::string child = node.at("child").string();
  j.child = model.body_index(child);
  if (j.child < 0) node.at("child").fail(fmt::format("unknown child body '{}'", child));
  if (j.child == j.parent) node.at("child").fail("a joint cannot connect a body to itself");

  // Bounded as shapes are: a joint 1e308 m from its body overflows every
  // position computed from it (the fuzzer found it through the penalty law).
  j.anchor_P = shape_point(node.at("anchor_in_parent"));
  j.anchor_C = shape_point(node.at("anchor_in_child"));

  const JsonNode axes = node.at("axes");
  const int dof = j.dof();
  axes.array_size(j.type == JointType::kHinge ? 1 : 2);
  j.axes[0] = axes.at(std::size_t{0}).unit_vec3();
  if (j.type == JointType::kHinge) {
    // Complete an orthonormal basis; only axes[0] is physical.
    j.axes[1] = j.axes[0].unitOrthogonal();
    j.axes[2] = j.axes[0].cross(j.axes[1]);
  } else {
    const Eigen::Vector3d second = axes.at(1).unit_vec3();
    if (std::abs(j.axes[0].dot(second)) > 1e-6)
      axes.at(1).fail("must be perpendicular to the first axis");
    if (j.type == JointType::kUniversal) {
      j.axes[1] = second;
      j.axes[2] = j.axes[0].cross(second);
    } else {  // ball: (swing, twist) given; swing2 = twist × swing
      j.axes[2] = second;
      j.axes[1] = second.cross(j.axes[0]);
    }
  }

  const JsonNode limits = node.at("limits");
  limits.array_size(dof);
  for (int k = 0; k < dof; ++k) {
    const JsonNode pair = limits.at(static_cast<std::size_t>(k));
    pair.array_size(2);
    const double lo = pair.at(std::size_t{0}).number();
    const double hi = pair.at(1).number();
    if (lo > hi)
      (dof == 1 ? limits : pair).fail(fmt::format("lower {} > upper {}", lo, hi));
    j.lower[k] = lo;
    j.upper[k] = hi;
  }
  const JsonNode torque = node.at("torque_limit");
  torque.array_size(dof);
  for (int k = 0; k < dof; ++k) j.torque_limit[k] = torque.at(static_cast<std::size_t>(k)).positive();
  for (int k = dof; k < 3; ++k) j.torque_limit[k] = j.torque_limit[0];
  return j;
}

// Orders joints parent-first and checks the joints form one tree over all bodies.
void order_as_tree(const JsonNode& joints_node, CharacterModel* model) {
  const int nb = static_cast<int>(model->bodies.size());
  std::vector<int> parent_joint(nb, -1);
  for (std::size_t i = 0; i < model->joints.size(); ++i) {
    const int c = model->joints[i].child;
    if (parent_joint[c] >= 0)
      joints_node.at(i).at("child").fail(fmt::format(
          "body '{}' already has parent joint '{}'", model->bodies[c].name,
          model->joints[parent_joint[c]].name));
    parent_joint[c] = static_cast<int>(i);
  }
  int root = -1;
  for (int b = 0; b < nb; ++b) {
    if (parent_joint[b] >= 0) continue;
    if (root >= 0)
      joints_node.fail(fmt::format("bodies '{}' and '{}' both lack a parent joint; exactly one root is allowed",
                                   model->bodies[root].name, model->bodies[b].name));
    root = b;
  }
  if (root < 0) joints_node.fail("the joints form a cycle: no body is the root");
  model->root = root;

  std::vector<bool> reached(nb, false);
  reached[root] = true;
  std::vector<JointDef> ordered;
  std::vector<bool> placed(model->joints.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < model->joints.size(); ++i) {
      if (placed[i] || !reached[model->joints[i].parent]) continue;
      placed[i] = true;
      reached[model->joints[i].child] = true;
      ordered.push_back(model->joints[i]);
      progress = true;
    }
  }
  for (std::size_t i = 0; i < placed.size(); ++i)
    if (!placed[i])
      joints_node.at(i).fail(fmt::format("joint '{}' is not connected to the root '{}' (cycle)",
                                         model->joints[i].name, model->bodies[root].name));
  model->joints = std::move(ordered);
}

// The "penalty_contact" section: every field optional (defaults: PenaltyContactParams).
PenaltyContactParams read_penalty_contact(const JsonNode& node) {
  node.require_object();
  PenaltyContactParams p;
  if (node.has("k_normal")) p.k_normal = node.at("k_normal").positive();
  if (node.has("d_normal")) p.d_normal = node.at("d_normal").non_negative();
  if (node.has("mu")) p.mu = node.at("mu").non_negative();
  if (node.has("k_tangent")) p.k_tangent = node.at("k_tangent").non_negative();
  if (node.has("d_tangent")) p.d_tangent = node.at("d_tangent").non_negative();
  return p;
}

void read_default_pose(const JsonNode& node, CharacterModel* model) {
  CharacterPose& pose = model->default_pose;
  pose = CharacterPose{};
  pose.joint_coordinates.assign(model->joints.size(), Eigen::Vector3d::Zero());
  pose.p_WR = node.at("root_position").vec3();
  if (pose.p_WR.cwiseAbs().maxCoeff() > kMaxRootOffset)
    node.at("root_position").fail(fmt::format("a coordinate beyond ±{} m of the field's origin", kMaxRootOffset));
  if (node.has("root_orientation")) {
    const JsonNode q = node.at("root_orientation");
    q.array_size(4);
    Eigen::Quaterniond quat(q.at(std::size_t{0}).number(), q.at(1).number(), q.at(2).number(),
                            q.at(3).number());
    // stableNorm: components near 1e308 must not overflow the norm to inf.
    const double norm = quat.coeffs().stableNorm();
    if (norm < 1e-9) q.fail("quaternion (w, x, y, z) must be non-zero");
    pose.q_WR = Eigen::Quaterniond(quat.coeffs() / norm);
  }
  if (!node.has("joints")) return;
  const JsonNode joints = node.at("joints");
  joints.require_object();
  for (auto it = joints.raw().begin(); it != joints.raw().end(); ++it) {
    const JsonNode value = joints.at(it.key().c_str());
    const int j = model->joint_index(it.key());
    if (j < 0) value.fail(fmt::format("unknown joint '{}'", it.key()));
    const JointDef& joint = model->joints[j];
    const int dof = joint.dof();
    value.array_size(dof);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < dof; ++k) c[k] = value.at(static_cast<std::size_t>(k)).number();
    const Eigen::Vector3d angles =
        joint.type == JointType::kBall ? joint_angles(joint, joint_rotation(joint, c)) : c;
    for (int k = 0; k < dof; ++k)
      if (angles[k] < joint.lower[k] - 1e-9 || angles[k] > joint.upper[k] + 1e-9)
        value.fail(fmt::format("coordinate {} = {} is outside the joint limits [{}, {}]", k,
                               angles[k], joint.lower[k], joint.upper[k]));
    pose.joint_coordinates[j] = c;
  }
}

CharacterModel parse_document(const nlohmann::json& doc, const std::string& source) {
  detail::ReadLog log;
  const JsonNode root(doc, "", source, &log);
  root.require_object();
  const std::string schema = root.at("schema").string();
  if (schema != kSchema)
    root.at("schema").fail(fmt::format("unsupported schema '{}' (expected '{}')", schema, kSchema));

  CharacterModel model;
  model.name = root.at("name").string();

  const JsonNode bodies = root.at("bodies");
  const std::size_t nb = bodies.array_size();
  if (nb == 0) bodies.fail("a character needs at least one body");
  for (std::size_t i = 0; i < nb; ++i) {
    BodyDef b = read_body(bodies.at(i));
    if (model.body_index(b.name) >= 0)
      bodies.at(i).at("name").fail(fmt::format("duplicate body name '{}'", b.name));
    model.bodies.push_back(std::move(b));
  }

  const JsonNode joints = root.at("joints");
  const std::size_t nj = joints.array_size();
  for (std::size_t i = 0; i < nj; ++i) {
    JointDef j = read_joint(joints.at(i), model);
    if (model.joint_index(j.name) >= 0)
      joints.at(i).at("name").fail(fmt::format("duplicate joint name '{}'", j.name));
    model.joints.push_back(std::move(j));
  }
  order_as_tree(joints, &model);
  if (root.has("penalty_contact")) model.penalty_contact = read_penalty_contact(root.at("penalty_contact"));
  read_default_pose(root.at("default_pose"), &model);
  log.reject_unread(doc, source);
  return model;
}

}  // namespace

CharacterModel parse_character(const std::string& json_text, const std::string& source) {
  return parse_document(parse_json_text(json_text, source), source);
}

CharacterModel load_character_file(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  return parse_character(text, detail::file_label(path));
}

const std::string& default_character_json() {
  static const std::string text(kBiped90Json);
  return text;
}

const CharacterModel& default_character() {
  static const CharacterModel model = parse_character(default_character_json(), "biped90.json");
  return model;
}

const std::string& human_feet_character_json() {
  static const std::string text(kBiped90HumanFeetJson);
  return text;
}

const CharacterModel& human_feet_character() {
  static const CharacterModel model = parse_character(human_feet_character_json(), "biped90_human_feet.json");
  return model;
}

}  // namespace soccerbiped
