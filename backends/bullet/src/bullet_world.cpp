// Bullet adapter: a character is one btMultiBody, a ball a btRigidBody, the
// field a static plane. Contact materials come from the core's WorldConfig and
// are written onto every contact point before each solve, so friction,
// restitution and softness are the same laws as in the ODE backend (Bullet's
// own product-combining of per-object values is bypassed).

#include "soccerbiped/bullet/bullet_backend.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodySphericalJointLimit.h>
#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/world/contact_rules.hpp"

namespace soccerbiped::bullet {
namespace {

static_assert(sizeof(btScalar) == sizeof(double), "SoccerBiped needs Bullet in double precision");

// Stored in btCollisionObject user indices: kind, owner, body.
// 1 + ObjectKind: Bullet leaves 0 for objects it makes itself.
enum Kind { kGround = 1, kCharacter = 2, kBall = 3, kBox = 4 };
// The ground's own collision filter group, so that a character body can be
// kept off the ground alone (set_ground_contact) and still touch the boxes.
constexpr int kGroundFilter = 1 << 6;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Quaterniond eig(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

int kind_of(const btCollisionObject* o) { return o->getUserIndex(); }

// User indices of collision objects: 1 + ObjectKind (0 is Bullet's default).
ObjectKind object_kind(int kind) { return static_cast<ObjectKind>(kind - 1); }
ContactPartner partner_of(int kind) { return contact_partner(object_kind(kind)); }

// A multibody world that stamps the core's contact materials onto every
// contact point between collision detection and the solve.
class MaterialWorld final : public btMultiBodyDynamicsWorld {
 public:
  MaterialWorld(btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
                btCollisionConfiguration* c, const WorldConfig* config)
      : btMultiBodyDynamicsWorld(d, b, s, c), config_(config) {}

  void solveConstraints(btContactSolverInfo& info) override {
    // The materials' spring–dampers as ERP/CFM at this step (as in ODE).
    info.m_erp2 = soft_constraint(config_->character_ground, info.m_timeStep).erp;
    const int n = getDispatcher()->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      btPersistentManifold* m = getDispatcher()->getManifoldByIndexInternal(i);
      const ContactMaterial& mat = material(kind_of(m->getBody0()), kind_of(m->getBody1()));
      const SoftConstraint soft = soft_constraint(mat, info.m_timeStep);
      // A ball's contact point that the solve leaves alone (the ball just off
      // the ground after a bounce) would keep its last impulse, and that stale
      // force would be read back as contact: the rolling resistance then kept
      // braking a ball in flight. Ball points start each solve from zero; the
      // ball is light, so warm starting them buys nothing.
      const bool ball = kind_of(m->getBody0()) == kBall || kind_of(m->getBody1()) == kBall;
      for (int k = 0; k < m->getNumContacts(); ++k) {
        btManifoldPoint& p = m->getContactPoint(k);
        if (ball) {
          p.m_appliedImpulse = 0;
          p.m_appliedImpulseLateral1 = 0;
          p.m_appliedImpulseLateral2 = 0;
        }
        p.m_combinedFriction = mat.friction;
        p.m_combinedRestitution = mat.restitution;
        p.m_combinedRollingFriction = 0;
        p.m_combinedSpinningFriction = 0;
        p.m_contactERP = soft.erp;
        p.m_contactCFM = soft.cfm;
        p.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_ERP | BT_CONTACT_FLAG_HAS_CONTACT_CFM;
      }
    }
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }

 private:
  const ContactMaterial& material(int a, int b) const {
    const ContactMaterial* m = contact_material(*config_, object_kind(a), object_kind(b));
    return m ? *m : config_->character_other;  // static pairs never reach the solver
  }

  const WorldConfig* config_;
};

class BulletWorld final : public World {
 public:
  explicit BulletWorld(const WorldConfig& config) : config_(config) {
    config_.validate();
    collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
    // Several plane contact points from the first touch, like ODE's dCollide.
    collision_config_->setPlaneConvexMultipointIterations(3, 3);
    dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    solver_ = std::make_unique<btMultiBodyConstraintSolver>();
    world_ = std::make_unique<MaterialWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                             collision_config_.get(), &config_);
    world_->setGravity(bt(config_.gravity_W));
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = config_.solver_iterations;
    // Box friction (each tangent direction limited to μN), as ODE's Approx1.
    info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
    info.m_restitutionVelocityThreshold = config_.ball_ground.bounce_velocity;
    info.m_globalCfm = 0;  // per-point CFM comes from the materials
    // Rigid-body (ball) penetration is always resolved by split impulse, so the
    // recovery adds no bounce; Bullet's default uses Baumgarte below 4 cm.
    info.m_splitImpulse = 1;
    info.m_splitImpulsePenetrationThreshold = 0;

    if (config_.ground) {
      ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
      ground_ = std::make_unique<btCollisionObject>();
      ground_->setCollisionShape(ground_shape_.get());
      ground_->setUserIndex(kGround);
      world_->addCollisionObject(ground_.get(), kGroundFilter,
                                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter ^ kGroundFilter);
    }
  }

  ~BulletWorld() override {
    // Remove in reverse dependency order; owned objects then free themselves.
    for (auto& c : limits_) world_->removeMultiBodyConstraint(c.get());
    for (auto& c : ball_limits_) world_->removeMultiBodyConstraint(c.get());
    for (auto& ch : characters_) {
      for (auto& col : ch->colliders) world_->removeCollisionObject(col.get());
      world_->removeMultiBody(ch->mb.get());
    }
    for (auto& ball : balls_) world_->removeRigidBody(ball->body.get());
    for (auto& box : boxes_) world_->removeCollisionObject(box.get());
    if (ground_) world_->removeCollisionObject(ground_.get());
  }

  std::string backend_name() const override { return "bullet"; }
  const WorldConfig& config() const override { return config_; }

  CharacterId add_character(const CharacterModel& model, const CharacterPose& pose) override {
    if (pose.joint_coordinates.size() != model.joints.size())
      throw DataError("bullet", "pose.joint_coordinates",
                      fmt::format("expected {} joints, got {}", model.joints.size(),
                                  pose.joint_coordinates.size()));
    const int id = static_cast<int>(characters_.size());
    auto ch = std::make_unique<Character>();
    ch->model = model;
    ch->contact.resize(model.bodies.size());

    // Link layout: every non-root body is a link; a universal joint adds a
    // massless link between its two revolutes.
    const int nb = static_cast<int>(model.bodies.size());
    ch->body_link.assign(nb, -1);  // -1: the base
    int n_links = 0;
    for (const JointDef& j : model.joints) n_links += j.type == JointType::kUniversal ? 2 : 1;
    const BodyDef& root = model.bodies[model.root];
    ch->mb = std::make_unique<btMultiBody>(n_links, root.mass, bt(root.inertia_B), false, false);
    btMultiBody* mb = ch->mb.get();
    ch->joint_links.resize(model.joints.size());
    int link = 0;
    const btQuaternion identity(0, 0, 0, 1);
    for (std::size_t ji = 0; ji < model.joints.size(); ++ji) {
      const JointDef& j = model.joints[ji];
      const BodyDef& child = model.bodies[j.child];
      const int parent_link = ch->body_link[j.parent];
      switch (j.type) {
        case JointType::kBall:
          mb->setupSpherical(link, child.mass, bt(child.inertia_B), parent_link, identity,
                             bt(j.anchor_P), bt(-j.anchor_C), true);
          ch->joint_links[ji] = {link, -1};
          break;
        case JointType::kHinge:
          mb->setupRevolute(link, child.mass, bt(child.inertia_B), parent_link, identity,
                            bt(j.axes[0]), bt(j.anchor_P), bt(-j.anchor_C), true);
          ch->joint_links[ji] = {link, -1};
          break;
        case JointType::kUniversal:
          // Parent → massless link at the pivot (axis 0) → child (axis 1).
          mb->setupRevolute(link, 0.0, btVector3(0, 0, 0), parent_link, identity, bt(j.axes[0]),
                            bt(j.anchor_P), btVector3(0, 0, 0), true);
          mb->setupRevolute(link + 1, child.mass, bt(child.inertia_B), link, identity,
                            bt(j.axes[1]), btVector3(0, 0, 0), bt(-j.anchor_C), true);
          ch->joint_links[ji] = {link, link + 1};
          ++link;
          break;
      }
      ch->body_link[j.child] = link;
      ++link;
    }
    mb->finalizeMultiDof();
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setMaxCoordinateVelocity(1e4);
    mb->setMaxAppliedImpulse(1e6);
    mb->setHasSelfCollision(false);
    mb->setCanSleep(false);

    // Pose: base from the root, joints from the coordinates.
    mb->setBasePos(bt(pose.p_WR));
    mb->setWorldToBaseRot(bt(pose.q_WR.normalized().conjugate()));
    mb->setBaseVel(bt(pose.v_W));
    mb->setBaseOmega(btVector3(0, 0, 0));
    for (std::size_t ji = 0; ji < model.joints.size(); ++ji) {
      const JointDef& j = model.joints[ji];
      const Eigen::Vector3d& c = pose.joint_coordinates[ji];
      const auto [l0, l1] = ch->joint_links[ji];
      if (j.type == JointType::kBall) {
        const Eigen::Quaterniond q = joint_rotation(j, c);
        const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
        mb->setJointPosMultiDof(l0, xyzw);
      } else {
        mb->setJointPos(l0, c.x());
        if (l1 >= 0) mb->setJointPos(l1, c.y());
      }
    }
    world_->addMultiBody(mb);

    // Limits. Ball joints: Bullet 3.24's spherical limit is symmetric about
    // each link axis, so each axis gets the tighter of the model's two bounds
    // (never more range than the model allows). Hinges and universals: exact.
    for (std::size_t ji = 0; ji < model.joints.size(); ++ji) {
      const JointDef& j = model.joints[ji];
      if (j.type == JointType::kBall) {
        double range[3] = {0.0, 0.0, 0.0};  // about the link's x, y, z
        for (int k = 0; k < 3; ++k) {
          int axis = 0;
          j.axes[k].cwiseAbs().maxCoeff(&axis);
          // Swing: the tighter bound. Twist (k = 2): the mean of the two, so the
          // hips keep enough yaw to turn the body (the model's hip twist is [−0.25, 1]).
          range[axis] = std::max(0.0, k == 2 ? 0.5 * (j.upper[k] - j.lower[k]) : std::min(-j.lower[k], j.upper[k]));
        }
        auto c = std::make_unique<btMultiBodySphericalJointLimit>(mb, ch->joint_links[ji].first, range[0],
                                                                  range[1], range[2], 1e4);
        world_->addMultiBodyConstraint(c.get());
        ball_limits_.push_back(std::move(c));
        continue;
      }
      const auto [l0, l1] = ch->joint_links[ji];
      add_limit(mb, l0, j.lower[0], j.upper[0]);
      if (l1 >= 0) add_limit(mb, l1, j.lower[1], j.upper[1]);
    }

    // Colliders.
    ch->body_collider.assign(nb, nullptr);
    for (int b = 0; b < nb; ++b) {
      const BodyDef& def = model.bodies[b];
      if (def.shapes.empty()) continue;
      auto shape = std::make_unique<btCompoundShape>();
      for (const Shape& s : def.shapes) shape->addChildShape(shape_transform(s), make_shape(s, ch.get()));
      const int l = ch->body_link[b];
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb, l);
      col->setCollisionShape(shape.get());
      col->setUserIndex(kCharacter);
      col->setUserIndex2(id);
      col->setUserIndex3(b);
      if (l < 0) mb->setBaseCollider(col.get());
      else mb->getLink(l).m_collider = col.get();
      world_->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
      ch->body_collider[b] = col.get();
      ch->compounds.push_back(std::move(shape));
      ch->colliders.push_back(std::move(col));
    }
    ch->world_to_local.resize(n_links + 1);
    ch->local_origin.resize(n_links + 1);
    ch->omega_local.resize(n_links + 1);
    ch->vel_local.resize(n_links + 1);
    mb->updateCollisionObjectWorldTransforms(ch->world_to_local, ch->local_origin);
    mb->compTreeLinkVelocities(&ch->omega_local[0], &ch->vel_local[0]);
    characters_.push_back(std::move(ch));
    return CharacterId{id};
  }

  BallId add_ball(const BallParams& params, const BallState& initial) override {
    if (!(params.mass > 0) || !(params.radius > 0) || !(params.inertia_factor > 0) ||
        !(params.rolling_resistance >= 0))
      throw DataError("bullet", "ball", "mass, radius and inertia factor must be > 0, rolling resistance >= 0");
    const int id = static_cast<int>(balls_.size());
    auto ball = std::make_unique<Ball>();
    ball->params = params;
    ball->shape = std::make_unique<btSphereShape>(params.radius);
    const double inertia = params.inertia();
    btRigidBody::btRigidBodyConstructionInfo ci(params.mass, nullptr, ball->shape.get(),
                                                btVector3(inertia, inertia, inertia));
    ball->body = std::make_unique<btRigidBody>(ci);
    ball->body->setDamping(0, 0);
    ball->body->setActivationState(DISABLE_DEACTIVATION);
    // Solve ball contacts only once they touch: Bullet's speculative contacts
    // (made ~2 mm early) would target e·v − gap/dt and eat the bounce.
    ball->body->setContactProcessingThreshold(0.0);
    ball->body->setUserIndex(kBall);
    ball->body->setUserIndex2(id);
    world_->addRigidBody(ball->body.get());
    balls_.push_back(std::move(ball));
    set_ball_state(BallId{id}, initial);
    return BallId{id};
  }

  BoxId add_static_box(const StaticBox& box) override {
    const int id = static_cast<int>(boxes_.size());
    box_shapes_.push_back(std::make_unique<btBoxShape>(bt(box.half_extents)));
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(box_shapes_.back().get());
    obj->setWorldTransform(btTransform(bt(box.q_W.normalized()), bt(box.center_W)));
    obj->setUserIndex(kBox);
    obj->setUserIndex2(id);
    world_->addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    boxes_.push_back(std::move(obj));
    return BoxId{id};
  }

  void add_joint_torques(CharacterId id, const Eigen::Vector3d* tau_W, int count) override {
    Character& ch = *characters_.at(id.index);
    const int n = std::min<int>(count, static_cast<int>(ch.model.joints.size()));
    for (int j = 0; j < n; ++j) {
      const JointDef& joint = ch.model.joints[j];
      add_body_torque(ch, joint.child, bt(tau_W[j]));
      add_body_torque(ch, joint.parent, -bt(tau_W[j]));
    }
  }

  void add_body_force(CharacterId id, int body, const Eigen::Vector3d& f) override {
    Character& ch = *characters_.at(id.index);
    const int l = ch.body_link.at(body);
    if (l < 0) ch.mb->addBaseForce(bt(f));
    else ch.mb->addLinkForce(l, bt(f));
  }

  void add_body_force_at(CharacterId id, int body, const Eigen::Vector3d& f,
                         const Eigen::Vector3d& p) override {
    Character& ch = *characters_.at(id.index);
    add_body_force(id, body, f);
    const int l = ch.body_link.at(body);
    const Eigen::Vector3d com = eig(ch.local_origin[l + 1]);
    add_body_torque(ch, body, bt((p - com).cross(f)));
  }


  void set_ground_contact(CharacterId id, int body, bool enabled) override {
    if (id.index < 0 || id.index >= static_cast<int>(characters_.size()) || body < 0 ||
        body >= static_cast<int>(characters_[id.index]->body_collider.size()))
      throw DataError("bullet", "set_ground_contact", fmt::format("no body {} in character {}", body, id.index));
    btMultiBodyLinkCollider* col = characters_[id.index]->body_collider[body];
    if (col == nullptr) return;  // a body without shapes touches nothing
    // Re-adding the collider is how Bullet takes a new filter mask.
    world_->removeCollisionObject(col);
    const int mask = enabled ? btBroadphaseProxy::AllFilter : btBroadphaseProxy::AllFilter ^ kGroundFilter;
    world_->addCollisionObject(col, btBroadphaseProxy::DefaultFilter, mask);
  }

  void set_ball_state(BallId id, const BallState& s) override {
    Ball& ball = *balls_.at(id.index);
    ball.body->setWorldTransform(btTransform(bt(s.q_WBl.normalized()), bt(s.p_WBl)));
    ball.body->setLinearVelocity(bt(s.v_WBl));
    ball.body->setAngularVelocity(bt(s.w_WBl));
    ball.contact.clear();
    ball.from_character.setZero();
  }

  void step(double dt) override {
    for (auto& ball : balls_) {
      const Eigen::Vector3d w = eig(ball->body->getAngularVelocity());
      const Eigen::Vector3d tau = rolling_resistance_torque(
          ball->params, w, std::max(0.0, ball->contact.from_ground_W.z()), dt);
      ball->body->applyTorque(bt(tau));
    }
    world_->stepSimulation(dt, 0, dt);  // exactly one fixed step
    for (auto& ch : characters_) {
      // Bullet's cached link transforms lag one step; recompute them.
      ch->mb->updateCollisionObjectWorldTransforms(ch->world_to_local, ch->local_origin);
      ch->mb->compTreeLinkVelocities(&ch->omega_local[0], &ch->vel_local[0]);
    }
    gather_contact_forces(dt);
    time_ += dt;
    ++steps_;
  }

  void read_character_state(CharacterId id, CharacterState* out) const override {
    const Character& ch = *characters_.at(id.index);
    if (out->bodies.size() != ch.model.bodies.size() || out->joints.size() != ch.model.joints.size())
      out->resize_for(ch.model);
    out->time = time_;
    for (std::size_t b = 0; b < ch.model.bodies.size(); ++b) {
      const int k = ch.body_link[b] + 1;  // arrays are base-first
      const Eigen::Quaterniond q_WB = eig(ch.world_to_local[k]).conjugate();
      BodyState& s = out->bodies[b];
      s.p_WB = eig(ch.local_origin[k]);
      s.q_WB = q_WB;
      s.v_WB = q_WB * eig(ch.vel_local[k]);
      s.w_WB = q_WB * eig(ch.omega_local[k]);
      s.contact = ch.contact[b];
    }
    complete_character_state(ch.model, out);
  }

  BallState ball_state(BallId id) const override {
    const Ball& ball = *balls_.at(id.index);
    BallState s;
    const btTransform& t = ball.body->getWorldTransform();
    s.p_WBl = eig(t.getOrigin());
    s.q_WBl = eig(t.getRotation());
    s.v_WBl = eig(ball.body->getLinearVelocity());
    s.w_WBl = eig(ball.body->getAngularVelocity());
    s.contact = ball.contact;
    s.from_character_W = ball.from_character;
    return s;
  }

  bool exact_ball_joint_limits() const override { return false; }
  const CharacterModel& character_model(CharacterId id) const override {
    return characters_.at(id.index)->model;
  }
  double time() const override { return time_; }
  std::int64_t steps() const override { return steps_; }

 private:
  struct Character {
    CharacterModel model;
    std::unique_ptr<btMultiBody> mb;
    std::vector<int> body_link;                   // body → link (-1 base)
    std::vector<std::pair<int, int>> joint_links;  // joint → (first link, second link or -1)
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btCompoundShape>> compounds;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    std::vector<btMultiBodyLinkCollider*> body_collider;  // per body, null without shapes
    std::vector<ContactForces> contact;
    btAlignedObjectArray<btQuaternion> world_to_local;
    btAlignedObjectArray<btVector3> local_origin;
    std::vector<btVector3> omega_local;
    std::vector<btVector3> vel_local;
  };
  struct Ball {
    BallParams params;
    std::unique_ptr<btSphereShape> shape;
    std::unique_ptr<btRigidBody> body;
    ContactForces contact;
    Eigen::Vector3d from_character = Eigen::Vector3d::Zero();
  };

  void add_limit(btMultiBody* mb, int link, double lo, double hi) {
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, link, lo, hi);
    c->setMaxAppliedImpulse(1e4);
    world_->addMultiBodyConstraint(c.get());
    limits_.push_back(std::move(c));
  }

  void add_body_torque(Character& ch, int body, const btVector3& t) {
    const int l = ch.body_link[body];
    if (l < 0) ch.mb->addBaseTorque(t);
    else ch.mb->addLinkTorque(l, t);
  }

  static btTransform shape_transform(const Shape& s) {
    btQuaternion q(0, 0, 0, 1);
    if (s.type == Shape::Type::kCapsule) {
      // btCapsuleShapeZ lies along its local z axis.
      q = bt(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                (s.to_B - s.from_B).normalized()));
    }
    return btTransform(q, bt(s.center_B));
  }

  static btCollisionShape* make_shape(const Shape& s, Character* owner) {
    std::unique_ptr<btCollisionShape> shape;
    switch (s.type) {
      case Shape::Type::kSphere:
        shape = std::make_unique<btSphereShape>(s.radius);
        break;
      case Shape::Type::kCapsule:
        shape = std::make_unique<btCapsuleShapeZ>(s.radius, (s.to_B - s.from_B).norm());
        break;
      case Shape::Type::kBox:
        // Bullet keeps a box's outer extents and puts the margin inside.
        shape = std::make_unique<btBoxShape>(bt(s.half_extents));
        break;
    }
    owner->shapes.push_back(std::move(shape));
    return owner->shapes.back().get();
  }

  ContactForces* record_for(const btCollisionObject* o) {
    switch (kind_of(o)) {
      case kCharacter: return &characters_[o->getUserIndex2()]->contact[o->getUserIndex3()];
      case kBall: return &balls_[o->getUserIndex2()]->contact;
      default: return nullptr;
    }
  }

  void gather_contact_forces(double dt) {
    for (auto& ch : characters_)
      for (auto& c : ch->contact) c.clear();
    for (auto& ball : balls_) {
      ball->contact.clear();
      ball->from_character.setZero();
    }
    const int n = dispatcher_->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
      const btCollisionObject* a = m->getBody0();
      const btCollisionObject* b = m->getBody1();
      for (int k = 0; k < m->getNumContacts(); ++k) {
        const btManifoldPoint& p = m->getContactPoint(k);
        // Rigid contacts rest at a tiny positive distance: an impulse also counts as touching.
        const bool touching = p.getDistance() <= 0 || p.m_appliedImpulse > 0;
        if (!touching) continue;
        // The normal points from b to a; impulses act on a along +normal and
        // along the friction directions.
        const btVector3 impulse = p.m_normalWorldOnB * p.m_appliedImpulse +
                                  p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                                  p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
        const Eigen::Vector3d f_a = eig(impulse) / dt;
        if (ContactForces* c = record_for(a)) c->add(partner_of(kind_of(b)), f_a, touching);
        if (ContactForces* c = record_for(b)) c->add(partner_of(kind_of(a)), -f_a, touching);
        if (kind_of(a) == kBall && kind_of(b) == kCharacter) balls_[a->getUserIndex2()]->from_character += f_a;
        if (kind_of(b) == kBall && kind_of(a) == kCharacter) balls_[b->getUserIndex2()]->from_character -= f_a;
      }
    }
  }

  WorldConfig config_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<MaterialWorld> world_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btCollisionObject> ground_;
  std::vector<std::unique_ptr<Character>> characters_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::vector<std::unique_ptr<btMultiBodySphericalJointLimit>> ball_limits_;
  std::vector<std::unique_ptr<Ball>> balls_;
  std::vector<std::unique_ptr<btCollisionShape>> box_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> boxes_;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace

std::unique_ptr<World> make_world(const WorldConfig& config) {
  return std::make_unique<BulletWorld>(config);
}

void register_backend(BackendRegistry& registry) { registry.add("bullet", &make_world); }

}  // namespace soccerbiped::bullet
