// MuJoCo adapter: describes characters, balls and boxes as an MJCF model,
// compiles it, applies the core's torques and forces as applied body wrenches,
// and reads state and contact forces back. It never decides a torque; the
// ball's rolling resistance is the core's law (rolling_resistance_torque),
// applied here.

#include "soccerbiped/mujoco/mujoco_backend.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/world/contact_rules.hpp"
#include "soccerbiped/world/engine_error.hpp"

namespace soccerbiped::mujoco {
namespace {

static_assert(sizeof(mjtNum) == sizeof(double), "SoccerBiped needs MuJoCo's double-precision mjtNum");
static_assert(mjVERSION_HEADER >= 220, "SoccerBiped's MuJoCo backend is written against MuJoCo 2.2");

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnlimited = 1e8;  // joint bounds beyond this [rad] are no limit

// MuJoCo's error handler must not return (MuJoCo exits if it does): the run
// ends as a failed simulation instead of the process.
[[noreturn]] void mujoco_error(const char* msg) { throw EngineError(fmt::format("MuJoCo error: {}", msg)); }

// MuJoCo's warnings are kept for the EngineError a step throws instead of
// being printed. A bad state (MuJoCo resets the data after it, and the reset
// also clears its warning counters) is counted here.
thread_local std::string last_warning;
thread_local long bad_states = 0;
void mujoco_warning(const char* msg) {
  last_warning = msg;
  if (std::strstr(msg, "unstable") != nullptr) ++bad_states;
}

void init_mujoco_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    mju_user_error = &mujoco_error;
    mju_user_warning = &mujoco_warning;
  });
}

std::string vec(const Eigen::Vector3d& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }
std::string quat(const Eigen::Quaterniond& q) {
  return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}", q.w(), q.x(), q.y(), q.z());
}
Eigen::Vector3d to_eigen(const mjtNum* v) { return {v[0], v[1], v[2]}; }

// What a compiled geom belongs to.
struct GeomTag {
  ObjectKind kind = ObjectKind::kGround;
  int owner = -1;  // character or ball index
  int body = -1;   // body index within the character
};

// The solver reference of a contact with `mat` at step `dt`: (time constant
// [s], damping ratio). MuJoCo's contact is a damped spring of natural
// frequency ω = 1/(τ·ζ). A bouncy contact gets the damping ratio of its
// restitution (e = exp(−πζ/√(1−ζ²))) and a stiffness set as ω·dt:
// - `lasting` contacts (a ball on the field: it rolls and rests there for
//   seconds) at 1/6. At 1/4 the step's lag pumped energy into a resting ball
//   (1.5 mm/s after 5 s), at 1.8 it bounced itself to 1.55 m; at 0.9 a ball
//   hopping with backspin left a bounce faster than it came (0.26 → 0.43 m/s).
//   A touch that begins slower than the bounce velocity (`slow`) keeps that
//   time constant, critically damped (a stiffer one, 3 ms, made a sliding
//   ball with sidespin curve 24% less than on ODE).
// - impacts (a toe on the ball, a ball on a post) at 0.8, near as short as the
//   step allows: a soft spring keeps a struck ball on the accelerating toe and
//   launched kicks too far (5/10/15 m commanded: 7.2/13.8/19.2 m at 1/6,
//   5.3/11.0/19.4 m at 0.5, 5.0/10.5/16.3 m at 0.9; ODE 5.1/10.2/15.6 m);
//   stiffer (1.2, 1.5) made the kick-distance family worse (9/20, 8/20).
//   Between 0.5 and 0.9 the kick families vary within their noise (20
//   trials); 0.7–0.8 kept the scenario tests' dribbles fall-free, 0.9 not.
// A contact without restitution (the character's) is critically damped with
// the material's time constant (damper over spring), never below MuJoCo's
// own 2·dt.
std::array<double, 2> solver_reference(const ContactMaterial& mat, double dt, bool lasting, bool slow = false) {
  if (mat.restitution <= 0) return {std::max(mat.damping / mat.stiffness, 2.0 * dt), 1.0};
  const double log_e = std::log(mat.restitution);
  const double zeta = -log_e / std::sqrt(kPi * kPi + log_e * log_e);
  const double omega_dt = lasting ? 1.0 / 6.0 : 0.8;
  return {dt / (omega_dt * zeta), slow ? 1.0 : zeta};
}

// Whether contacts between kinds `a` and `b` last (see solver_reference).
bool lasting_pair(ObjectKind a, ObjectKind b) {
  return (a == ObjectKind::kBall && b == ObjectKind::kGround) || (a == ObjectKind::kGround && b == ObjectKind::kBall);
}

class MujocoWorld final : public World {
 public:
  explicit MujocoWorld(const WorldConfig& config) : config_(config) {
    config_.validate();
    init_mujoco_once();
    mj_defaultVFS(&vfs_);
  }

  ~MujocoWorld() override {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
    mj_deleteVFS(&vfs_);
  }

  std::string backend_name() const override { return "mujoco"; }
  const WorldConfig& config() const override { return config_; }

  CharacterId add_character(const CharacterModel& model, const CharacterPose& pose) override {
    if (pose.joint_coordinates.size() != model.joints.size())
      throw DataError("mujoco", "pose.joint_coordinates",
                      fmt::format("expected {} joints, got {}", model.joints.size(),
                                  pose.joint_coordinates.size()));
    Character ch;
    ch.model = model;
    ch.initial = pose;
    ch.contact.resize(model.bodies.size());
    ch.ground_contact.assign(model.bodies.size(), true);
    characters_.push_back(std::move(ch));
    invalidate_model();
    return CharacterId{static_cast<int>(characters_.size()) - 1};
  }

  BallId add_ball(const BallParams& params, const BallState& initial) override {
    if (!(params.mass > 0) || !(params.radius > 0) || !(params.inertia_factor > 0) ||
        !(params.rolling_resistance >= 0))
      throw DataError("mujoco", "ball", "mass, radius and inertia factor must be > 0, rolling resistance >= 0");
    Ball ball;
    ball.params = params;
    ball.initial = initial;
    balls_.push_back(ball);
    invalidate_model();
    return BallId{static_cast<int>(balls_.size()) - 1};
  }

  BoxId add_static_box(const StaticBox& box) override {
    boxes_.push_back(box);
    invalidate_model();
    return BoxId{static_cast<int>(boxes_.size()) - 1};
  }

  void add_joint_torques(CharacterId id, const Eigen::Vector3d* tau_W, int count) override {
    ensure_compiled();
    const Character& ch = characters_.at(id.index);
    const int n = std::min<int>(count, static_cast<int>(ch.model.joints.size()));
    for (int j = 0; j < n; ++j) {
      const JointDef& joint = ch.model.joints[j];
      add_wrench(ch.body_id[joint.child], Eigen::Vector3d::Zero(), tau_W[j]);
      add_wrench(ch.body_id[joint.parent], Eigen::Vector3d::Zero(), -tau_W[j]);
    }
  }

  void add_body_force(CharacterId id, int body, const Eigen::Vector3d& f_W) override {
    ensure_compiled();
    add_wrench(characters_.at(id.index).body_id.at(body), f_W, Eigen::Vector3d::Zero());
  }

  void add_body_force_at(CharacterId id, int body, const Eigen::Vector3d& f_W,
                         const Eigen::Vector3d& p_W) override {
    ensure_compiled();
    ensure_forward();  // the COM where the force's moment is taken
    const int b = characters_.at(id.index).body_id.at(body);
    add_wrench(b, f_W, (p_W - to_eigen(data_->xipos + 3 * b)).cross(f_W));
  }

  void set_ground_contact(CharacterId id, int body, bool enabled) override {
    if (id.index < 0 || id.index >= static_cast<int>(characters_.size()) || body < 0 ||
        body >= static_cast<int>(characters_[id.index].ground_contact.size()))
      throw DataError("mujoco", "set_ground_contact", fmt::format("no body {} in character {}", body, id.index));
    auto flag = characters_[id.index].ground_contact[body];
    if (flag == enabled) return;
    characters_[id.index].ground_contact[body] = enabled;
    invalidate_model();  // the contact pairs are part of the compiled model
  }

  void set_ball_state(BallId id, const BallState& s) override {
    Ball& ball = balls_.at(id.index);
    ball.initial = s;
    ball.pending = true;
    ball.contact.clear();
    ball.from_character.setZero();
    if (model_ && !dirty_) write_ball_state(ball);
  }

  void step(double dt) override {
    if (!(dt > 0)) throw DataError("mujoco", "step", fmt::format("dt must be > 0, got {}", dt));
    ensure_compiled();
    if (model_->opt.timestep != dt) set_timestep(dt);
    const long unstable_before = instability_warnings();
    ensure_forward();
    apply_rolling_resistance(dt);
    mj_step2(model_, data_);
    gather_contact_forces();
    mju_zero(data_->xfrc_applied, 6 * model_->nbody);
    set_ball_bounce();
    mj_step1(model_, data_);  // poses after the step, and the next step's contacts
    check_numbers(unstable_before);
    time_ += dt;
    ++steps_;
  }

  void read_character_state(CharacterId id, CharacterState* out) const override {
    ensure_compiled();
    ensure_forward();
    const Character& ch = characters_.at(id.index);
    if (out->bodies.size() != ch.model.bodies.size() || out->joints.size() != ch.model.joints.size())
      out->resize_for(ch.model);
    out->time = time_;
    for (std::size_t i = 0; i < ch.body_id.size(); ++i) {
      const int b = ch.body_id[i];
      BodyState& s = out->bodies[i];
      s.p_WB = to_eigen(data_->xipos + 3 * b);
      const mjtNum* q = data_->xquat + 4 * b;
      s.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      body_velocity(b, &s.v_WB, &s.w_WB);
      s.contact = ch.contact[i];
    }
    complete_character_state(ch.model, out);
  }

  BallState ball_state(BallId id) const override {
    ensure_compiled();
    ensure_forward();
    const Ball& ball = balls_.at(id.index);
    BallState s;
    s.p_WBl = to_eigen(data_->xipos + 3 * ball.body);
    const mjtNum* q = data_->xquat + 4 * ball.body;
    s.q_WBl = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    body_velocity(ball.body, &s.v_WBl, &s.w_WBl);
    s.contact = ball.contact;
    s.from_character_W = ball.from_character;
    return s;
  }

  const CharacterModel& character_model(CharacterId id) const override { return characters_.at(id.index).model; }
  double time() const override { return time_; }
  std::int64_t steps() const override { return steps_; }

 private:
  struct Character {
    CharacterModel model;
    CharacterPose initial;                 // until first compiled
    std::vector<bool> ground_contact;
    std::vector<ContactForces> contact;
    bool compiled = false;                 // present in the compiled model
    std::vector<int> body_id;              // per body: MuJoCo body id
  };
  struct Ball {
    BallParams params;
    BallState initial;                     // until compiled (and after a teleport)
    ContactForces contact;
    Eigen::Vector3d from_character = Eigen::Vector3d::Zero();
    bool pending = true;                   // `initial` still to be written into the model
    int body = -1;
    int qpos = -1;
    int dof = -1;
    int ground_pair = -1;                  // the ball–field contact pair
    bool slow_touch = true;                // its touch began below the bounce velocity
  };

  // ---- the model: MJCF text from the scene, compiled on first use --------

  void invalidate_model() { dirty_ = true; }

  // Compiling is filling a cache of the scene; a const read may need it
  // (worlds are never created const, so the cast is sound).
  void ensure_compiled() const {
    if (dirty_ || !model_) const_cast<MujocoWorld*>(this)->compile();
  }
  void ensure_forward() const {
    if (stale_) {
      set_ball_bounce();
      mj_step1(model_, data_);  // kinematics and contacts of the current state
      stale_ = false;
    }
  }

  void compile() {
    mjModel* old_model = model_;
    mjData* old_data = data_;
    const std::string xml = mjcf();
    mj_deleteFileVFS(&vfs_, "scene.xml");
    if (mj_makeEmptyFileVFS(&vfs_, "scene.xml", static_cast<int>(xml.size())) != 0)
      throw EngineError("MuJoCo: cannot hold the generated model in its virtual file system");
    const int file = mj_findFileVFS(&vfs_, "scene.xml");
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs_.filedata[file]));
    char error[1000] = "";
    mjModel* m = mj_loadXML("scene.xml", &vfs_, error, sizeof error);
    if (!m) throw EngineError(fmt::format("MuJoCo rejected the generated model: {}", error));
    model_ = m;
    data_ = mj_makeData(model_);
    dirty_ = false;
    stale_ = true;
    index_model();
    carry_state(old_model, old_data);
    if (old_data) mj_deleteData(old_data);
    if (old_model) mj_deleteModel(old_model);
  }

  std::string mjcf() const {
    const double dt = model_ ? model_->opt.timestep : 1.0 / 2000.0;
    std::string s = fmt::format(
        "<mujoco model=\"soccerbiped\">\n"
        "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
        "<option timestep=\"{:.17g}\" gravity=\"{}\" cone=\"elliptic\" solver=\"Newton\" iterations=\"{}\" "
        "tolerance=\"1e-10\"/>\n"
        "<default><geom contype=\"0\" conaffinity=\"0\"/>"
        "<joint limited=\"false\" solreflimit=\"0.001 1\"/></default>\n<worldbody>\n",
        dt, vec(config_.gravity_W), config_.solver_iterations);
    if (config_.ground) s += "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>\n";
    for (std::size_t b = 0; b < boxes_.size(); ++b)
      s += fmt::format("<geom name=\"box{}\" type=\"box\" pos=\"{}\" size=\"{}\" quat=\"{}\"/>\n", b,
                       vec(boxes_[b].center_W), vec(boxes_[b].half_extents), quat(boxes_[b].q_W.normalized()));
    for (std::size_t c = 0; c < characters_.size(); ++c) s += character_mjcf(static_cast<int>(c));
    for (std::size_t i = 0; i < balls_.size(); ++i) {
      const BallParams& p = balls_[i].params;
      s += fmt::format(
          "<body name=\"ball{0}\"><freejoint name=\"ball{0}\"/>"
          "<inertial pos=\"0 0 0\" mass=\"{1:.17g}\" diaginertia=\"{2:.17g} {2:.17g} {2:.17g}\"/>"
          "<geom name=\"ball{0}\" type=\"sphere\" size=\"{3:.17g}\"/></body>\n",
          i, p.mass, p.inertia(), p.radius);
    }
    s += "</worldbody>\n<contact>\n" + contact_pairs(dt) + "</contact>\n</mujoco>\n";
    return s;
  }

  static std::string body_name(int c, int b) { return fmt::format("c{}b{}", c, b); }
  static std::string geom_name(int c, int b, int k) { return fmt::format("c{}b{}g{}", c, b, k); }

  std::string character_mjcf(int c) const {
    const CharacterModel& model = characters_[c].model;
    std::vector<std::vector<int>> child_joints(model.bodies.size());
    for (std::size_t j = 0; j < model.joints.size(); ++j)
      child_joints[model.joints[j].parent].push_back(static_cast<int>(j));
    std::string s;
    // Depth-first: a body element holds the bodies its joints carry.
    auto emit = [&](auto&& self, int body, int via_joint) -> void {
      const BodyDef& def = model.bodies[body];
      const Eigen::Vector3d pos =
          via_joint < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(model.joints[via_joint].anchor_P - model.joints[via_joint].anchor_C);
      s += fmt::format("<body name=\"{}\" pos=\"{}\">", body_name(c, body), vec(pos));
      if (via_joint < 0)
        s += fmt::format("<freejoint name=\"c{}root\"/>", c);
      else
        s += joint_mjcf(c, via_joint);
      s += fmt::format("<inertial pos=\"0 0 0\" mass=\"{:.17g}\" diaginertia=\"{}\"/>", def.mass, vec(def.inertia_B));
      for (std::size_t k = 0; k < def.shapes.size(); ++k) s += shape_mjcf(def.shapes[k], geom_name(c, body, static_cast<int>(k)));
      s += "\n";
      for (int j : child_joints[body]) self(self, model.joints[j].child, j);
      s += "</body>\n";
    };
    emit(emit, model.root, -1);
    return s;
  }

  std::string joint_mjcf(int c, int j) const {
    const JointDef& joint = characters_[c].model.joints[j];
    std::string s;
    for (int k = 0; k < joint.dof(); ++k) {
      s += fmt::format("<joint name=\"c{}j{}_{}\" type=\"hinge\" pos=\"{}\" axis=\"{}\"", c, j, k,
                       vec(joint.anchor_C), vec(joint.axes[k]));
      if (joint.lower[k] > -kUnlimited && joint.upper[k] < kUnlimited)
        s += fmt::format(" limited=\"true\" range=\"{:.17g} {:.17g}\"", joint.lower[k], joint.upper[k]);
      s += "/>";
    }
    return s;
  }

  static std::string shape_mjcf(const Shape& shape, const std::string& name) {
    switch (shape.type) {
      case Shape::Type::kSphere:
        return fmt::format("<geom name=\"{}\" type=\"sphere\" size=\"{:.17g}\" pos=\"{}\"/>", name, shape.radius,
                           vec(shape.center_B));
      case Shape::Type::kCapsule:
        return fmt::format("<geom name=\"{}\" type=\"capsule\" size=\"{:.17g}\" fromto=\"{} {}\"/>", name,
                           shape.radius, vec(shape.from_B), vec(shape.to_B));
      case Shape::Type::kBox:
        return fmt::format("<geom name=\"{}\" type=\"box\" size=\"{}\" pos=\"{}\"/>", name, vec(shape.half_extents),
                           vec(shape.center_B));
    }
    return {};
  }

  // Every pair that may touch, listed explicitly with its material: the pair
  // rules of world.hpp (a character's bodies never touch each other, static
  // objects never touch each other).
  std::string contact_pairs(double dt) const {
    std::vector<std::pair<std::string, ObjectKind>> movers;  // (geom name, kind), with ground flag below
    std::vector<bool> touches_ground;
    std::vector<int> owner;
    for (std::size_t c = 0; c < characters_.size(); ++c)
      for (std::size_t b = 0; b < characters_[c].model.bodies.size(); ++b)
        for (std::size_t k = 0; k < characters_[c].model.bodies[b].shapes.size(); ++k) {
          movers.emplace_back(geom_name(int(c), int(b), int(k)), ObjectKind::kCharacter);
          touches_ground.push_back(characters_[c].ground_contact[b]);
          owner.push_back(int(c));
        }
    for (std::size_t i = 0; i < balls_.size(); ++i) {
      movers.emplace_back(fmt::format("ball{}", i), ObjectKind::kBall);
      touches_ground.push_back(true);
      owner.push_back(-1);
    }
    std::string s;
    auto pair = [&](const std::string& a, ObjectKind ka, const std::string& b, ObjectKind kb) {
      const ContactMaterial* mat = contact_material(config_, ka, kb);
      if (!mat) return;
      const auto ref = solver_reference(*mat, dt, lasting_pair(ka, kb));
      s += fmt::format(
          "<pair geom1=\"{}\" geom2=\"{}\" condim=\"3\" friction=\"{:.17g} {:.17g} 0 0 0\" solref=\"{:.17g} {:.17g}\" "
          "solimp=\"0.95 0.99 0.001\"/>\n",
          a, b, mat->friction, mat->friction, ref[0], ref[1]);
    };
    for (std::size_t i = 0; i < movers.size(); ++i) {
      if (config_.ground && touches_ground[i]) pair("ground", ObjectKind::kGround, movers[i].first, movers[i].second);
      for (std::size_t b = 0; b < boxes_.size(); ++b)
        pair(fmt::format("box{}", b), ObjectKind::kBox, movers[i].first, movers[i].second);
      for (std::size_t j = i + 1; j < movers.size(); ++j) {
        const bool same_character = owner[i] >= 0 && owner[i] == owner[j];
        if (!same_character) pair(movers[i].first, movers[i].second, movers[j].first, movers[j].second);
      }
    }
    return s;
  }

  // Restitution only above the bounce velocity, as ODE and Bullet do it: a
  // ball settling on the field is critically damped (bouncy, it kept hopping
  // on its own). Decided as a touch begins and kept until it ends; set before
  // the contacts are made (mj_step1).
  void set_ball_bounce() const {
    for (Ball& ball : const_cast<MujocoWorld*>(this)->balls_) {
      if (ball.ground_pair < 0) continue;
      const double approach = -data_->qvel[ball.dof + 2];  // [m/s] toward the field
      if (!ball.contact.touches_ground) ball.slow_touch = approach < config_.ball_ground.bounce_velocity;
      const auto ref = solver_reference(config_.ball_ground, model_->opt.timestep, true, ball.slow_touch);
      model_->pair_solref[mjNREF * ball.ground_pair] = ref[0];
      model_->pair_solref[mjNREF * ball.ground_pair + 1] = ref[1];
    }
  }

  // After a dt change the pairs' solver references follow the new step.
  void set_timestep(double dt) {
    model_->opt.timestep = dt;
    for (int p = 0; p < model_->npair; ++p) {
      const ObjectKind a = geom_tags_[model_->pair_geom1[p]].kind;
      const ObjectKind b = geom_tags_[model_->pair_geom2[p]].kind;
      const auto ref = solver_reference(*contact_material(config_, a, b), dt, lasting_pair(a, b));
      model_->pair_solref[mjNREF * p] = ref[0];
      model_->pair_solref[mjNREF * p + 1] = ref[1];
    }
  }

  int id_of(int type, const std::string& name) const {
    const int id = mj_name2id(model_, type, name.c_str());
    if (id < 0) throw EngineError(fmt::format("MuJoCo model lost '{}'", name));
    return id;
  }

  void index_model() {
    geom_tags_.assign(model_->ngeom, GeomTag{ObjectKind::kBox, -1, -1});
    if (config_.ground) geom_tags_[id_of(mjOBJ_GEOM, "ground")] = GeomTag{ObjectKind::kGround, -1, -1};
    for (std::size_t c = 0; c < characters_.size(); ++c) {
      Character& ch = characters_[c];
      ch.body_id.resize(ch.model.bodies.size());
      for (std::size_t b = 0; b < ch.model.bodies.size(); ++b) {
        ch.body_id[b] = id_of(mjOBJ_BODY, body_name(int(c), int(b)));
        for (std::size_t k = 0; k < ch.model.bodies[b].shapes.size(); ++k)
          geom_tags_[id_of(mjOBJ_GEOM, geom_name(int(c), int(b), int(k)))] =
              GeomTag{ObjectKind::kCharacter, int(c), int(b)};
      }
    }
    for (std::size_t i = 0; i < balls_.size(); ++i) {
      Ball& ball = balls_[i];
      const std::string name = fmt::format("ball{}", i);
      ball.body = id_of(mjOBJ_BODY, name);
      const int joint = id_of(mjOBJ_JOINT, name);
      ball.qpos = model_->jnt_qposadr[joint];
      ball.dof = model_->jnt_dofadr[joint];
      const int geom = id_of(mjOBJ_GEOM, name);
      geom_tags_[geom] = GeomTag{ObjectKind::kBall, int(i), -1};
      ball.ground_pair = -1;
      for (int p = 0; p < model_->npair; ++p)
        if (model_->pair_geom2[p] == geom && geom_tags_[model_->pair_geom1[p]].kind == ObjectKind::kGround)
          ball.ground_pair = p;
    }
  }

  // The new model's state: every joint the old model had keeps its
  // coordinates, velocities and pending wrenches; new objects start in the
  // state they were added with.
  void carry_state(const mjModel* old_model, const mjData* old_data) {
    if (old_model) {
      for (int j = 0; j < old_model->njnt; ++j) {
        const char* name = mj_id2name(old_model, mjOBJ_JOINT, j);
        const int nj = name ? mj_name2id(model_, mjOBJ_JOINT, name) : -1;
        if (nj < 0 || model_->jnt_type[nj] != old_model->jnt_type[j]) continue;
        const bool free = old_model->jnt_type[j] == mjJNT_FREE;
        mju_copy(data_->qpos + model_->jnt_qposadr[nj], old_data->qpos + old_model->jnt_qposadr[j], free ? 7 : 1);
        mju_copy(data_->qvel + model_->jnt_dofadr[nj], old_data->qvel + old_model->jnt_dofadr[j], free ? 6 : 1);
      }
      for (int b = 1; b < old_model->nbody; ++b) {
        const char* name = mj_id2name(old_model, mjOBJ_BODY, b);
        const int nb = name ? mj_name2id(model_, mjOBJ_BODY, name) : -1;
        if (nb > 0) mju_copy(data_->xfrc_applied + 6 * nb, old_data->xfrc_applied + 6 * b, 6);
      }
    }
    for (Character& ch : characters_)
      if (!ch.compiled) {
        write_character_pose(ch);
        ch.compiled = true;
      }
    for (Ball& ball : balls_)
      if (ball.pending) write_ball_state(ball);  // new, or teleported while the model was out of date
  }

  void write_character_pose(const Character& ch) {
    const CharacterPose& pose = ch.initial;
    const int c = static_cast<int>(&ch - characters_.data());
    const int root = id_of(mjOBJ_JOINT, fmt::format("c{}root", c));
    mjtNum* q = data_->qpos + model_->jnt_qposadr[root];
    mjtNum* v = data_->qvel + model_->jnt_dofadr[root];
    const Eigen::Quaterniond q_WR = pose.q_WR.normalized();
    q[0] = pose.p_WR.x(); q[1] = pose.p_WR.y(); q[2] = pose.p_WR.z();
    q[3] = q_WR.w(); q[4] = q_WR.x(); q[5] = q_WR.y(); q[6] = q_WR.z();
    v[0] = pose.v_W.x(); v[1] = pose.v_W.y(); v[2] = pose.v_W.z();
    v[3] = v[4] = v[5] = 0.0;
    for (std::size_t j = 0; j < ch.model.joints.size(); ++j) {
      const JointDef& joint = ch.model.joints[j];
      const Eigen::Vector3d angles = joint_angles(joint, joint_rotation(joint, pose.joint_coordinates[j]));
      for (int k = 0; k < joint.dof(); ++k) {
        const int hinge = id_of(mjOBJ_JOINT, fmt::format("c{}j{}_{}", c, j, k));
        data_->qpos[model_->jnt_qposadr[hinge]] = angles[k];
        data_->qvel[model_->jnt_dofadr[hinge]] = 0.0;
      }
    }
  }

  void write_ball_state(Ball& ball) {
    const BallState& s = ball.initial;
    const Eigen::Quaterniond q = s.q_WBl.normalized();
    mjtNum* p = data_->qpos + ball.qpos;
    p[0] = s.p_WBl.x(); p[1] = s.p_WBl.y(); p[2] = s.p_WBl.z();
    p[3] = q.w(); p[4] = q.x(); p[5] = q.y(); p[6] = q.z();
    // A free joint's angular velocity is in the body frame.
    const Eigen::Vector3d w_B = q.conjugate() * s.w_WBl;
    mjtNum* v = data_->qvel + ball.dof;
    v[0] = s.v_WBl.x(); v[1] = s.v_WBl.y(); v[2] = s.v_WBl.z();
    v[3] = w_B.x(); v[4] = w_B.y(); v[5] = w_B.z();
    ball.pending = false;
    stale_ = true;
  }

  // ---- a step ------------------------------------------------------------

  void add_wrench(int body, const Eigen::Vector3d& f_W, const Eigen::Vector3d& tau_W) {
    mjtNum* w = data_->xfrc_applied + 6 * body;
    for (int k = 0; k < 3; ++k) {
      w[k] += f_W[k];
      w[3 + k] += tau_W[k];
    }
  }

  void apply_rolling_resistance(double dt) {
    for (const Ball& ball : balls_) {
      Eigen::Vector3d v, w;
      body_velocity(ball.body, &v, &w);
      const Eigen::Vector3d tau =
          rolling_resistance_torque(ball.params, w, std::max(0.0, ball.contact.from_ground_W.z()), dt);
      add_wrench(ball.body, Eigen::Vector3d::Zero(), tau);
    }
  }

  // Linear velocity of the COM and angular velocity [W] of a body.
  void body_velocity(int body, Eigen::Vector3d* v_W, Eigen::Vector3d* w_W) const {
    mjtNum vel[6];
    mj_objectVelocity(model_, data_, mjOBJ_BODY, body, vel, 0);
    *w_W = Eigen::Vector3d(vel[0], vel[1], vel[2]);
    *v_W = Eigen::Vector3d(vel[3], vel[4], vel[5]);
  }

  ContactForces* record_for(const GeomTag& t) {
    if (t.kind == ObjectKind::kCharacter) return &characters_[t.owner].contact[t.body];
    if (t.kind == ObjectKind::kBall) return &balls_[t.owner].contact;
    return nullptr;
  }

  // The contacts of this step (found at its start) with the forces the solve
  // gave them: the contact frame's first axis is the normal from geom1 to
  // geom2, and the force is geom1's on geom2.
  void gather_contact_forces() {
    for (Character& ch : characters_)
      for (ContactForces& c : ch.contact) c.clear();
    for (Ball& ball : balls_) {
      ball.contact.clear();
      ball.from_character.setZero();
    }
    for (int i = 0; i < data_->ncon; ++i) {
      const mjContact& con = data_->contact[i];
      mjtNum f_C[6];
      mj_contactForce(model_, data_, i, f_C);
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(con.frame);
      const Eigen::Vector3d on_2 = frame.transpose() * Eigen::Vector3d(f_C[0], f_C[1], f_C[2]);
      const GeomTag& a = geom_tags_[con.geom1];
      const GeomTag& b = geom_tags_[con.geom2];
      if (ContactForces* r = record_for(a)) r->add(contact_partner(b.kind), -on_2);
      if (ContactForces* r = record_for(b)) r->add(contact_partner(a.kind), on_2);
      if (a.kind == ObjectKind::kBall && b.kind == ObjectKind::kCharacter) balls_[a.owner].from_character -= on_2;
      if (b.kind == ObjectKind::kBall && a.kind == ObjectKind::kCharacter) balls_[b.owner].from_character += on_2;
    }
  }

  static long instability_warnings() { return bad_states; }

  // MuJoCo resets the data when a state goes bad; the run must end instead
  // of teleporting the character to the model's reference pose.
  void check_numbers(long unstable_before) {
    bool finite = instability_warnings() == unstable_before;
    for (int k = 0; finite && k < model_->nq; ++k) finite = std::isfinite(data_->qpos[k]);
    for (int k = 0; finite && k < model_->nv; ++k) finite = std::isfinite(data_->qvel[k]);
    if (!finite)
      throw EngineError(fmt::format("MuJoCo found a bad state of {} at t = {:.4f} s and would reset it ({})",
                                    body_in_warning(), time_ + model_->opt.timestep, last_warning));
  }

  // The body a MuJoCo "bad value at DOF i" warning is about, by our names.
  std::string body_in_warning() const {
    const char* at = std::strstr(last_warning.c_str(), "DOF ");
    if (!at) return "the world";
    const int index = std::atoi(at + 4);
    int body = -1;
    if (last_warning.find("QPOS") != std::string::npos) {
      for (int j = 0; j < model_->njnt; ++j)
        if (model_->jnt_qposadr[j] <= index) body = model_->jnt_bodyid[j];
    } else if (index >= 0 && index < model_->nv) {
      body = model_->dof_bodyid[index];
    }
    for (const Character& ch : characters_)
      for (std::size_t b = 0; b < ch.body_id.size(); ++b)
        if (ch.body_id[b] == body) return fmt::format("body '{}'", ch.model.bodies[b].name);
    for (std::size_t i = 0; i < balls_.size(); ++i)
      if (balls_[i].body == body) return fmt::format("ball {}", i);
    return "the world";
  }

  WorldConfig config_;
  mjVFS vfs_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  bool dirty_ = true;
  mutable bool stale_ = true;
  std::vector<GeomTag> geom_tags_;  // per MuJoCo geom id
  std::vector<Character> characters_;
  std::vector<Ball> balls_;
  std::vector<StaticBox> boxes_;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace

std::unique_ptr<World> make_world(const WorldConfig& config) { return std::make_unique<MujocoWorld>(config); }

void register_backend(BackendRegistry& registry) { registry.add("mujoco", &make_world); }

}  // namespace soccerbiped::mujoco
