#pragma once
/// @file
/// The small interface a physics engine implements for the core.
///
/// A world holds a ground plane, characters, balls and static boxes. A control
/// tick is: read_character_state → (controller) → apply_joint_torques → step.
/// Forces and torques added between two steps act during the next step only.
///
/// The rules every backend keeps (the contract kit, contract/contract.hpp,
/// checks them on each one; libsoccerbiped/docs/backends.md has them with the
/// materials' mapping per engine):
/// - Step: step(dt) integrates once; afterwards the poses and twists are those
///   at the end of the step, and the contact forces are those that acted
///   during it (ContactForces: summed per body, by the kind on the other side).
/// - A touch: `touches_*` is true when a contact with that partner existed
///   during the step — a contact point (penetration, or an impulse at a resting
///   distance) — even where its force was zero.
/// - Pairs: which ContactMaterial (world/contact_material.hpp: behaviour, not
///   engine parameters) applies to which pair of object kinds is
///   contact_material() (world/contact_rules.hpp). A character's own bodies
///   never touch each other; static boxes and the ground never touch. Ball–
///   ground friction is isotropic (along the slip, not a box on world axes).
/// - Rolling resistance: the backend adds rolling_resistance_torque()
///   (model/ball.hpp) to each ball before each step, from the ground's normal
///   force on it during the previous step.
/// - Bodies may be added between any two steps (a ball released mid-run) and
///   behave as if added at the start.

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/static_box.hpp"
#include "soccerbiped/world/world_config.hpp"

namespace soccerbiped {

/// Handles are indices in creation order.
struct CharacterId { int index = -1; };
struct BallId { int index = -1; };
struct BoxId { int index = -1; };

class World {
 public:
  virtual ~World() = default;
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// "ode", "bullet", ...
  virtual std::string backend_name() const = 0;
  virtual const WorldConfig& config() const = 0;

  /// Adds a character in `pose`. The model is copied. Throws DataError if the
  /// pose does not fit the model.
  virtual CharacterId add_character(const CharacterModel& model, const CharacterPose& pose) = 0;
  virtual BallId add_ball(const BallParams& params, const BallState& initial) = 0;
  virtual BoxId add_static_box(const StaticBox& box) = 0;

  /// Joint torques τ_J [N·m], world frame, one per joint in model order:
  /// +τ on the child, −τ on the parent. Components a joint cannot produce
  /// (the constrained directions of hinges and universals) are absorbed by it.
  /// Accumulates until the next step.
  virtual void add_joint_torques(CharacterId id, const Eigen::Vector3d* tau_W, int count) = 0;
  /// A force [N], W, at the COM of a body of a character. Until the next step.
  virtual void add_body_force(CharacterId id, int body, const Eigen::Vector3d& f_W) = 0;
  /// A force [N], W, applied at world point p_W [m] of a body. Until the next step.
  virtual void add_body_force_at(CharacterId id, int body, const Eigen::Vector3d& f_W,
                                 const Eigen::Vector3d& p_W) = 0;
  /// Whether the engine lets `body` of a character touch the ground (on by
  /// default). Off, the body passes through the field plane and the core's
  /// penalty contact model (PenaltyGround) gives its ground force instead; it
  /// still touches balls, boxes and other characters. Any time, from the next
  /// step on. A backend that cannot throws DataError (this default).
  virtual void set_ground_contact(CharacterId /*id*/, int /*body*/, bool /*enabled*/) {
    throw DataError("--contact", backend_name(),
                    "this backend cannot switch off a body's ground contact, which the penalty contact model needs");
  }
  /// Teleport a ball (release, reset). Its contact record is cleared.
  virtual void set_ball_state(BallId id, const BallState& state) = 0;

  /// Advances exactly one step of `dt` seconds (dt > 0). Throws EngineError
  /// if the engine stops on an internal error (the world is then unusable).
  virtual void step(double dt) = 0;

  /// Fills `out` (sized by the caller with resize_for, or resized here once).
  virtual void read_character_state(CharacterId id, CharacterState* out) const = 0;
  virtual BallState ball_state(BallId id) const = 0;

  /// Whether ball-joint limits bound exactly the Euler angles of JointDef
  /// (true), or only approximately (an engine without such limits; see the
  /// backend's header for what it does instead).
  virtual bool exact_ball_joint_limits() const { return true; }

  virtual const CharacterModel& character_model(CharacterId id) const = 0;
  /// Simulated time [s] and steps taken since creation.
  virtual double time() const = 0;
  virtual std::int64_t steps() const = 0;
};

}  // namespace soccerbiped
