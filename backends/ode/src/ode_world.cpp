// ODE adapter: builds characters, balls and boxes as ODE bodies, joints and
// geoms, applies the core's torques and forces, and reads state and contact
// forces back. It never decides a torque; the ball's rolling resistance is the
// core's law (rolling_resistance_torque), applied here.

#include "soccerbiped/ode/ode_backend.hpp"

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <ode/ode.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/world/contact_rules.hpp"
#include "soccerbiped/world/engine_error.hpp"

namespace soccerbiped::ode {
namespace {

static_assert(sizeof(dReal) == sizeof(double), "SoccerBiped needs ODE built in double precision");

// What a geom belongs to; stored as the geom's user data.
using Kind = ObjectKind;
struct GeomTag {
  Kind kind = Kind::kGround;
  int owner = -1;  // character or ball index
  int body = -1;   // body index within the character
  bool ground_contact = true;  // a character body the engine lets touch the ground
};

Eigen::Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }
Eigen::Quaterniond quat_from_ode(const dReal* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
void quat_to_ode(const Eigen::Quaterniond& q, dQuaternion out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

// ODE reports "zero length vector in dRFrom2Axes" whenever a universal joint's
// first axis is set while the second is still unset: harmless, and every
// character has two. Everything else ODE says goes to stderr as before.
void ode_message(int errnum, const char* msg, va_list ap) {
  if (std::strstr(msg, "zero length vector") != nullptr) return;
  std::fprintf(stderr, "ODE Message %d: ", errnum);
  std::vfprintf(stderr, msg, ap);
  std::fputc('\n', stderr);
}

// ODE's error and debug handlers must not return (ODE aborts if they do):
// the run ends as a blown-up simulation instead of the process.
[[noreturn]] void ode_fatal(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw EngineError(fmt::format("ODE internal error {}: {}", errnum, text));
}

void init_ode_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    dInitODE2(0);
    dSetMessageHandler(&ode_message);
    dSetErrorHandler(&ode_fatal);
    dSetDebugHandler(&ode_fatal);
  });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

ContactPartner partner_of(Kind k) { return contact_partner(k); }

class OdeWorld final : public World {
 public:
  explicit OdeWorld(const WorldConfig& config) : config_(config) {
    config_.validate();
    init_ode_once();
    world_ = dWorldCreate();
    space_ = dSimpleSpaceCreate(nullptr);  // fixed pair order: deterministic
    contact_group_ = dJointGroupCreate(0);
    dWorldSetGravity(world_, config_.gravity_W.x(), config_.gravity_W.y(), config_.gravity_W.z());
    dWorldSetContactSurfaceLayer(world_, 0.001);
    dWorldSetContactMaxCorrectingVel(world_, 1.0);
    dRandSetSeed(config_.seed);
    if (config_.ground) {
      ground_ = dCreatePlane(space_, 0, 0, 1, 0);
      dGeomSetData(ground_, new_tag(Kind::kGround, -1, -1));
    }
    contacts_.resize(kMaxContacts);
  }

  ~OdeWorld() override {
    dJointGroupDestroy(contact_group_);
    dSpaceDestroy(space_);  // destroys the geoms it holds
    dWorldDestroy(world_);  // and the bodies and joints
  }

  std::string backend_name() const override { return "ode"; }
  const WorldConfig& config() const override { return config_; }

  CharacterId add_character(const CharacterModel& model, const CharacterPose& pose) override {
    if (pose.joint_coordinates.size() != model.joints.size())
      throw DataError("ode", "pose.joint_coordinates",
                      fmt::format("expected {} joints, got {}", model.joints.size(),
                                  pose.joint_coordinates.size()));
    const int id = static_cast<int>(characters_.size());
    auto ch = std::make_unique<Character>();
    ch->model = model;
    ch->contact.resize(model.bodies.size());

    // Build everything in the zero pose, where body axes are world axes and
    // ODE measures joint angles from, then move to the requested pose.
    CharacterPose zero = model.zero_pose();
    zero.p_WR = pose.p_WR;
    zero.q_WR = Eigen::Quaterniond::Identity();
    const std::vector<BodyPose> zero_poses = forward_kinematics(model, zero);
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
      const BodyDef& def = model.bodies[i];
      dBodyID b = dBodyCreate(world_);
      dMass m;
      dMassSetParameters(&m, def.mass, 0, 0, 0, def.inertia_B.x(), def.inertia_B.y(),
                         def.inertia_B.z(), 0, 0, 0);
      dBodySetMass(b, &m);
      dBodySetPosition(b, zero_poses[i].p_WB.x(), zero_poses[i].p_WB.y(), zero_poses[i].p_WB.z());
      GeomTag* tag = new_tag(Kind::kCharacter, id, static_cast<int>(i));
      for (const Shape& s : def.shapes) attach_shape(b, s, tag);
      ch->bodies.push_back(b);
      ch->tags.push_back(tag);
    }
    for (const JointDef& j : model.joints) create_joint(ch.get(), j, zero_poses);

    const std::vector<BodyPose> poses = forward_kinematics(model, pose);
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
      dBodyID b = ch->bodies[i];
      dBodySetPosition(b, poses[i].p_WB.x(), poses[i].p_WB.y(), poses[i].p_WB.z());
      dQuaternion q;
      quat_to_ode(poses[i].q_WB, q);
      dBodySetQuaternion(b, q);
      dBodySetLinearVel(b, pose.v_W.x(), pose.v_W.y(), pose.v_W.z());
      dBodySetAngularVel(b, 0, 0, 0);
    }
    characters_.push_back(std::move(ch));
    return CharacterId{id};
  }

  BallId add_ball(const BallParams& params, const BallState& initial) override {
    if (!(params.mass > 0) || !(params.radius > 0) || !(params.inertia_factor > 0) ||
        !(params.rolling_resistance >= 0))
      throw DataError("ode", "ball", "mass, radius and inertia factor must be > 0, rolling resistance >= 0");
    const int id = static_cast<int>(balls_.size());
    Ball ball;
    ball.params = params;
    ball.body = dBodyCreate(world_);
    dMass m;
    const double inertia = params.inertia();
    dMassSetParameters(&m, params.mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
    dBodySetMass(ball.body, &m);
    ball.geom = dCreateSphere(space_, params.radius);
    dGeomSetBody(ball.geom, ball.body);
    dGeomSetData(ball.geom, new_tag(Kind::kBall, id, -1));
    balls_.push_back(ball);
    set_ball_state(BallId{id}, initial);
    return BallId{id};
  }

  BoxId add_static_box(const StaticBox& box) override {
    const int id = static_cast<int>(boxes_.size());
    dGeomID g = dCreateBox(space_, 2 * box.half_extents.x(), 2 * box.half_extents.y(),
                           2 * box.half_extents.z());
    dGeomSetPosition(g, box.center_W.x(), box.center_W.y(), box.center_W.z());
    dQuaternion q;
    quat_to_ode(box.q_W.normalized(), q);
    dGeomSetQuaternion(g, q);
    dGeomSetData(g, new_tag(Kind::kBox, id, -1));
    boxes_.push_back(g);
    return BoxId{id};
  }

  void add_joint_torques(CharacterId id, const Eigen::Vector3d* tau_W, int count) override {
    Character& ch = *characters_.at(id.index);
    const int n = std::min<int>(count, static_cast<int>(ch.model.joints.size()));
    for (int j = 0; j < n; ++j) {
      const JointDef& joint = ch.model.joints[j];
      const Eigen::Vector3d& t = tau_W[j];
      dBodyAddTorque(ch.bodies[joint.child], t.x(), t.y(), t.z());
      dBodyAddTorque(ch.bodies[joint.parent], -t.x(), -t.y(), -t.z());
    }
  }

  void add_body_force(CharacterId id, int body, const Eigen::Vector3d& f) override {
    dBodyAddForce(characters_.at(id.index)->bodies.at(body), f.x(), f.y(), f.z());
  }

  void add_body_force_at(CharacterId id, int body, const Eigen::Vector3d& f,
                         const Eigen::Vector3d& p) override {
    dBodyAddForceAtPos(characters_.at(id.index)->bodies.at(body), f.x(), f.y(), f.z(), p.x(),
                       p.y(), p.z());
  }


  void set_ground_contact(CharacterId id, int body, bool enabled) override {
    if (id.index < 0 || id.index >= static_cast<int>(characters_.size()) || body < 0 ||
        body >= static_cast<int>(characters_[id.index]->tags.size()))
      throw DataError("ode", "set_ground_contact", fmt::format("no body {} in character {}", body, id.index));
    characters_[id.index]->tags[body]->ground_contact = enabled;
  }

  void set_ball_state(BallId id, const BallState& s) override {
    Ball& ball = balls_.at(id.index);
    dBodySetPosition(ball.body, s.p_WBl.x(), s.p_WBl.y(), s.p_WBl.z());
    dQuaternion q;
    quat_to_ode(s.q_WBl.normalized(), q);
    dBodySetQuaternion(ball.body, q);
    dBodySetLinearVel(ball.body, s.v_WBl.x(), s.v_WBl.y(), s.v_WBl.z());
    dBodySetAngularVel(ball.body, s.w_WBl.x(), s.w_WBl.y(), s.w_WBl.z());
    ball.contact.clear();
    ball.from_character.setZero();
  }

  void step(double dt) override {
    for (Ball& ball : balls_) {
      const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(ball.body));
      const Eigen::Vector3d tau =
          rolling_resistance_torque(ball.params, w, std::max(0.0, ball.contact.from_ground_W.z()), dt);
      dBodyAddTorque(ball.body, tau.x(), tau.y(), tau.z());
    }
    used_contacts_ = 0;
    dt_ = dt;  // the contacts' ERP and CFM depend on it
    dSpaceCollide(space_, this, &OdeWorld::near_callback);
    if (config_.iterative_solver) {
      dWorldSetQuickStepNumIterations(world_, config_.solver_iterations);
      dWorldQuickStep(world_, dt);
    } else {
      dWorldStep(world_, dt);
    }
    gather_contact_forces();
    dJointGroupEmpty(contact_group_);
    time_ += dt;
    ++steps_;
  }

  void read_character_state(CharacterId id, CharacterState* out) const override {
    const Character& ch = *characters_.at(id.index);
    if (out->bodies.size() != ch.model.bodies.size() || out->joints.size() != ch.model.joints.size())
      out->resize_for(ch.model);
    out->time = time_;
    for (std::size_t i = 0; i < ch.bodies.size(); ++i) {
      BodyState& b = out->bodies[i];
      b.p_WB = to_eigen(dBodyGetPosition(ch.bodies[i]));
      b.q_WB = quat_from_ode(dBodyGetQuaternion(ch.bodies[i]));
      b.v_WB = to_eigen(dBodyGetLinearVel(ch.bodies[i]));
      b.w_WB = to_eigen(dBodyGetAngularVel(ch.bodies[i]));
      b.contact = ch.contact[i];
    }
    complete_character_state(ch.model, out);
  }

  BallState ball_state(BallId id) const override {
    const Ball& ball = balls_.at(id.index);
    BallState s;
    s.p_WBl = to_eigen(dBodyGetPosition(ball.body));
    s.q_WBl = quat_from_ode(dBodyGetQuaternion(ball.body));
    s.v_WBl = to_eigen(dBodyGetLinearVel(ball.body));
    s.w_WBl = to_eigen(dBodyGetAngularVel(ball.body));
    s.contact = ball.contact;
    s.from_character_W = ball.from_character;
    return s;
  }

  const CharacterModel& character_model(CharacterId id) const override {
    return characters_.at(id.index)->model;
  }
  double time() const override { return time_; }
  std::int64_t steps() const override { return steps_; }

 private:
  static constexpr std::size_t kMaxContacts = 2048;
  static constexpr int kMaxPointsPerPair = 4;

  struct Character {
    CharacterModel model;
    std::vector<dBodyID> bodies;
    std::vector<GeomTag*> tags;  // per body, shared by its geoms
    std::vector<ContactForces> contact;
  };
  struct Ball {
    BallParams params;
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    ContactForces contact;
    Eigen::Vector3d from_character = Eigen::Vector3d::Zero();
  };
  struct ContactRecord {
    dJointFeedback feedback;
    const GeomTag* a;
    const GeomTag* b;
  };

  GeomTag* new_tag(Kind kind, int owner, int body) {
    tags_.push_back(GeomTag{kind, owner, body});  // deque: stable addresses
    return &tags_.back();
  }

  void attach_shape(dBodyID body, const Shape& s, GeomTag* tag) {
    dGeomID g = nullptr;
    switch (s.type) {
      case Shape::Type::kSphere:
        g = dCreateSphere(space_, s.radius);
        break;
      case Shape::Type::kCapsule:
        g = dCreateCapsule(space_, s.radius, (s.to_B - s.from_B).norm());
        break;
      case Shape::Type::kBox:
        g = dCreateBox(space_, 2 * s.half_extents.x(), 2 * s.half_extents.y(), 2 * s.half_extents.z());
        break;
    }
    dGeomSetBody(g, body);
    dGeomSetOffsetPosition(g, s.center_B.x(), s.center_B.y(), s.center_B.z());
    if (s.type == Shape::Type::kCapsule) {
      // ODE capsules lie along their local z axis.
      const Eigen::Quaterniond q =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (s.to_B - s.from_B).normalized());
      dQuaternion oq;
      quat_to_ode(q, oq);
      dGeomSetOffsetQuaternion(g, oq);
    }
    dGeomSetData(g, tag);
  }

  // Sets a child orientation R_WC = R_WP · R(axis, angle) for a moment to learn
  // the sign ODE gives that rotation, then restores the zero pose.
  template <typename ReadAngle>
  double probe_sign(dBodyID child, const Eigen::Quaterniond& q_rel, ReadAngle read) {
    dQuaternion q;
    quat_to_ode(q_rel, q);
    dBodySetQuaternion(child, q);
    const double angle = read();
    quat_to_ode(Eigen::Quaterniond::Identity(), q);
    dBodySetQuaternion(child, q);
    return angle;
  }

  void create_joint(Character* ch, const JointDef& j, const std::vector<BodyPose>& zero_poses) {
    dBodyID parent = ch->bodies[j.parent];
    dBodyID child = ch->bodies[j.child];
    const Eigen::Vector3d anchor = zero_poses[j.parent].p_WB + j.anchor_P;  // zero pose: B ∥ W
    constexpr double kProbe = 0.1;
    auto rot = [](const Eigen::Vector3d& axis, double a) {
      return Eigen::Quaterniond(Eigen::AngleAxisd(a, axis));
    };
    // ODE's angle for a positive child rotation may come out negative; the
    // probe tells, and the stops are given in ODE's sense.
    auto stops = [](double sign, double lo, double hi) {
      return sign > 0 ? std::array<double, 2>{lo, hi} : std::array<double, 2>{-hi, -lo};
    };
    switch (j.type) {
      case JointType::kHinge: {
        dJointID h = dJointCreateHinge(world_, nullptr);
        dJointAttach(h, parent, child);
        dJointSetHingeAnchor(h, anchor.x(), anchor.y(), anchor.z());
        dJointSetHingeAxis(h, j.axes[0].x(), j.axes[0].y(), j.axes[0].z());
        const double s = probe_sign(child, rot(j.axes[0], kProbe), [&] { return dJointGetHingeAngle(h); });
        const auto st = stops(s, j.lower[0], j.upper[0]);
        dJointSetHingeParam(h, dParamLoStop, st[0]);
        dJointSetHingeParam(h, dParamHiStop, st[1]);
        break;
      }
      case JointType::kUniversal: {
        dJointID u = dJointCreateUniversal(world_, nullptr);
        dJointAttach(u, parent, child);
        dJointSetUniversalAnchor(u, anchor.x(), anchor.y(), anchor.z());
        dJointSetUniversalAxis1(u, j.axes[0].x(), j.axes[0].y(), j.axes[0].z());
        dJointSetUniversalAxis2(u, j.axes[1].x(), j.axes[1].y(), j.axes[1].z());
        const double s1 = probe_sign(child, rot(j.axes[0], kProbe), [&] { return dJointGetUniversalAngle1(u); });
        const double s2 = probe_sign(child, rot(j.axes[1], kProbe), [&] { return dJointGetUniversalAngle2(u); });
        const auto st1 = stops(s1, j.lower[0], j.upper[0]);
        const auto st2 = stops(s2, j.lower[1], j.upper[1]);
        dJointSetUniversalParam(u, dParamLoStop, st1[0]);
        dJointSetUniversalParam(u, dParamHiStop, st1[1]);
        dJointSetUniversalParam(u, dParamLoStop2, st2[0]);
        dJointSetUniversalParam(u, dParamHiStop2, st2[1]);
        break;
      }
      case JointType::kBall: {
        dJointID b = dJointCreateBall(world_, nullptr);
        dJointAttach(b, parent, child);
        dJointSetBallAnchor(b, anchor.x(), anchor.y(), anchor.z());
        // Limits: an Euler-mode angular motor, axis 0 on the parent, axis 2 on the child.
        dJointID m = dJointCreateAMotor(world_, nullptr);
        dJointAttach(m, parent, child);
        dJointSetAMotorMode(m, dAMotorEuler);
        dJointSetAMotorAxis(m, 0, 1, j.axes[0].x(), j.axes[0].y(), j.axes[0].z());
        dJointSetAMotorAxis(m, 2, 2, j.axes[2].x(), j.axes[2].y(), j.axes[2].z());
        static constexpr int kLo[3] = {dParamLoStop, dParamLoStop2, dParamLoStop3};
        static constexpr int kHi[3] = {dParamHiStop, dParamHiStop2, dParamHiStop3};
        // ODE's Euler angles use the same axes (a1 = a2 × a0) but the opposite
        // sign of ours (measured on 0.16.2; the ball-limit contract test pins it).
        // They are only computed inside a step, so they cannot be probed here.
        for (int k = 0; k < 3; ++k) {
          const auto st = stops(-1.0, j.lower[k], j.upper[k]);
          dJointSetAMotorParam(m, kLo[k], st[0]);
          dJointSetAMotorParam(m, kHi[k], st[1]);
        }
        break;
      }
    }
  }

  static void near_callback(void* data, dGeomID o1, dGeomID o2) {
    static_cast<OdeWorld*>(data)->collide_pair(o1, o2);
  }

  void collide_pair(dGeomID o1, dGeomID o2) {
    const auto* a = static_cast<const GeomTag*>(dGeomGetData(o1));
    const auto* b = static_cast<const GeomTag*>(dGeomGetData(o2));
    const bool a_static = a->kind == Kind::kGround || a->kind == Kind::kBox;
    const bool b_static = b->kind == Kind::kGround || b->kind == Kind::kBox;
    if (a_static && b_static) return;
    if ((a->kind == Kind::kGround && !b->ground_contact) || (b->kind == Kind::kGround && !a->ground_contact)) return;
    if (a->kind == Kind::kCharacter && b->kind == Kind::kCharacter && a->owner == b->owner) return;
    const ContactMaterial* mat = material(a->kind, b->kind);
    if (mat == nullptr) return;

    dContactGeom geoms[kMaxPointsPerPair];
    const int n = dCollide(o1, o2, kMaxPointsPerPair, geoms, sizeof(dContactGeom));
    dBodyID b1 = dGeomGetBody(o1);
    dBodyID b2 = dGeomGetBody(o2);
    for (int i = 0; i < n; ++i) {
      dContact c{};
      c.geom = geoms[i];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      if (mat->restitution > 0) c.surface.mode |= dContactBounce;
      c.surface.mu = mat->friction;
      c.surface.bounce = mat->restitution;
      c.surface.bounce_vel = mat->bounce_velocity;
      const SoftConstraint soft = soft_constraint(*mat, dt_);
      c.surface.soft_erp = soft.erp;
      c.surface.soft_cfm = soft.cfm;
      if (mat == &config_.ball_ground) align_friction_with_slip(b1, b2, &c);
      dJointID joint = dJointCreateContact(world_, contact_group_, &c);
      dJointAttach(joint, b1, b2);
      if (used_contacts_ < contacts_.size()) {
        ContactRecord& rec = contacts_[used_contacts_++];
        rec.a = a;
        rec.b = b;
        dJointSetFeedback(joint, &rec.feedback);
      }
    }
  }

  // A sliding ball feels friction along its slip only (isotropic Coulomb, as
  // Bullet's velocity-dependent friction direction gives). ODE's default box is
  // fixed to the plane's axes, and a ball sliding with sidespin then curved by
  // an amount that depended on its heading in the world (up to twice as much at
  // 0.5 rad). Only ball–ground: with the toe on the ball the default box aimed
  // better (the same change there scattered long kicks' launch by ±0.3 rad).
  static void align_friction_with_slip(dBodyID b1, dBodyID b2, dContact* c) {
    const dReal* p = c->geom.pos;
    dVector3 v1{0, 0, 0, 0}, v2{0, 0, 0, 0};
    if (b1) dBodyGetPointVel(b1, p[0], p[1], p[2], v1);
    if (b2) dBodyGetPointVel(b2, p[0], p[1], p[2], v2);
    const Eigen::Vector3d n(c->geom.normal[0], c->geom.normal[1], c->geom.normal[2]);
    const Eigen::Vector3d rel(v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]);
    const Eigen::Vector3d slip = rel - rel.dot(n) * n;
    if (slip.norm() < 1e-9) return;  // no slip: any box will do
    const Eigen::Vector3d dir = slip.normalized();
    c->fdir1[0] = dir.x();
    c->fdir1[1] = dir.y();
    c->fdir1[2] = dir.z();
    c->surface.mu2 = 0;
    c->surface.mode |= dContactFDir1 | dContactMu2;
  }

  const ContactMaterial* material(Kind a, Kind b) const { return contact_material(config_, a, b); }

  ContactForces* record_for(const GeomTag* t) {
    if (t->kind == Kind::kCharacter) return &characters_[t->owner]->contact[t->body];
    if (t->kind == Kind::kBall) return &balls_[t->owner].contact;
    return nullptr;
  }

  void gather_contact_forces() {
    for (auto& ch : characters_)
      for (auto& c : ch->contact) c.clear();
    for (auto& ball : balls_) {
      ball.contact.clear();
      ball.from_character.setZero();
    }
    for (std::size_t i = 0; i < used_contacts_; ++i) {
      const ContactRecord& rec = contacts_[i];
      const Eigen::Vector3d f1 = to_eigen(rec.feedback.f1);  // on the body of geom a
      const Eigen::Vector3d f2 = to_eigen(rec.feedback.f2);  // on the body of geom b
      if (ContactForces* c = record_for(rec.a)) c->add(partner_of(rec.b->kind), f1);
      if (ContactForces* c = record_for(rec.b)) c->add(partner_of(rec.a->kind), f2);
      if (rec.a->kind == Kind::kBall && rec.b->kind == Kind::kCharacter)
        balls_[rec.a->owner].from_character += f1;
      if (rec.b->kind == Kind::kBall && rec.a->kind == Kind::kCharacter)
        balls_[rec.b->owner].from_character += f2;
    }
  }

  WorldConfig config_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dGeomID ground_ = nullptr;
  std::deque<GeomTag> tags_;
  std::vector<std::unique_ptr<Character>> characters_;
  std::vector<Ball> balls_;
  std::vector<dGeomID> boxes_;
  std::vector<ContactRecord> contacts_;
  std::size_t used_contacts_ = 0;
  double dt_ = 0.0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace

std::unique_ptr<World> make_world(const WorldConfig& config) {
  return std::make_unique<OdeWorld>(config);
}

void register_backend(BackendRegistry& registry) { registry.add("ode", &make_world); }

}  // namespace soccerbiped::ode
