#pragma once
// Hand-made character states for engine-free controller tests: a pose by
// forward kinematics, then moved, set in motion and loaded on its feet.

#include <Eigen/Core>

#include "soccerbiped/control/side.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped::testing {

class StateBuilder {
 public:
  /// Starts from the model's default pose, at rest, nothing touching.
  explicit StateBuilder(const CharacterModel& model);

  /// Body poses of `pose` (forward kinematics).
  StateBuilder& pose(const CharacterPose& pose);
  /// Moves every body by dp_W [m].
  StateBuilder& shift(const Eigen::Vector3d& dp_W);
  /// Moves the COM to p_WCom [m] (every body by the same offset).
  StateBuilder& com_at(const Eigen::Vector3d& p_WCom);
  /// Every body moves with v_W [m/s] (so the COM does too).
  StateBuilder& velocity(const Eigen::Vector3d& v_W);
  /// The ground pushes up on that foot with f_z [N].
  StateBuilder& foot_force(Side side, double f_z);
  StateBuilder& time(double t);

  CharacterState build() const;

 private:
  const CharacterModel* model_;
  CharacterState state_;
};

}  // namespace soccerbiped::testing
