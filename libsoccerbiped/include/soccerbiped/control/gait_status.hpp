#pragma once
/// @file
/// What the walk publishes about its gait each tick: the narrow seam through
/// which skills and runners see the walk (never its internals).

#include <optional>

#include <Eigen/Core>

#include "soccerbiped/control/side.hpp"

namespace soccerbiped {

struct GaitStatus {
  Side stance = Side::kLeft;
  Side swing = Side::kRight;
  int state_index = 0;       ///< the gait state (WalkControllerDef::states)
  double phase = 0.0;        ///< of the gait state, in [0, 1] (may pass 1 while waiting for touch-down)
  int steps_taken = 0;       ///< stance changes so far
  double heading_reference = 0.0;  ///< the heading the walk steers to (rate-limited command) [rad]
  double desired_velocity = 0.0;   ///< the sagittal feedback's v_des [m/s], heading frame
  double planned_step_time = 0.0;  ///< this step's duration as planned now [s]
  /// This step's requested landing point for the swing ankle [m], W, if any.
  std::optional<Eigen::Vector3d> footstep_target_W;
  /// The request the step that just ended aimed at (set at touch-down), if any.
  std::optional<Eigen::Vector3d> last_footstep_target_W;
  Eigen::Vector3d last_footstep_W = Eigen::Vector3d::Zero();  ///< where the last touch-down put the stance ankle [m], W
};

}  // namespace soccerbiped
