#pragma once
/// @file
/// The seed's penalty ground for one character: the law of
/// model/penalty_contact.hpp at every contact point of its bodies, applied
/// through World::add_body_force_at, with the engine's own ground contact of
/// those bodies switched off. A run's tick is
///   apply(state) → World::step → read_character_state → report_into(state),
/// so the snapshot's ground forces are the forces that acted during the step,
/// as with engine contact, and controllers, FEL and the fall detector read
/// them unchanged.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/model/penalty_contact.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped {

/// Who computes the feet's ground contact: the engine, or the core's penalty model.
enum class ContactModel { kEngine, kPenalty };

/// "engine" or "penalty".
const char* contact_model_name(ContactModel model);
/// Parses "engine" or "penalty"; throws DataError(source, text) for anything else.
ContactModel parse_contact_model(const std::string& text, const std::string& source);

/// One contact point and what the ground did to it at the last apply().
struct PenaltyPoint {
  int body = 0;
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< on the body [m], B
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< where it was [m], W
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< the ground's force on it for the next step [N], W
  PenaltyPointMemory memory;
};

class PenaltyGround {
 public:
  /// Takes every contact point of `model` (added to `world` as `id`) and
  /// switches off the engine's ground contact of their bodies. Throws
  /// DataError if the model has no points or the backend cannot switch.
  PenaltyGround(World* world, CharacterId id, const CharacterModel& model);

  /// Computes each point's force from `state` (read after the last step) and
  /// adds it to the world for the next step.
  void apply(const CharacterState& state);
  /// Writes the forces of the step just taken into `state` (read after it):
  /// each body's ground force and touch, and the feet's ground reaction.
  void report_into(CharacterState* state) const;

  const std::vector<PenaltyPoint>& points() const { return points_; }
  const PenaltyContactParams& params() const { return params_; }

 private:
  World* world_;
  CharacterId id_;
  PenaltyContactParams params_;
  std::vector<PenaltyPoint> points_;
  std::vector<int> bodies_;  ///< bodies with points, ascending
};

/// One warning per foot (or other body with points) whose points the law
/// cannot integrate stably at step dt [s] (penalty_contact_stable), with the
/// mass a point carries taken as the foot's mass over its points. Empty when
/// all are stable.
std::vector<std::string> penalty_stability_warnings(const CharacterModel& model, double dt);

}  // namespace soccerbiped
