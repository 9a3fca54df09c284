#pragma once
/// @file
/// Everything the walk remembers between ticks, in one copyable struct:
/// WalkController::compute is const, so a run can be snapshotted, reset or
/// run twice from the same point by copying this.

#include "soccerbiped/control/balance_memory.hpp"
#include "soccerbiped/control/fel_channels.hpp"
#include "soccerbiped/control/gait_fsm.hpp"
#include "soccerbiped/control/pose_targets.hpp"
#include "soccerbiped/control/steering.hpp"

namespace soccerbiped {

struct WalkMemory {
  GaitMemory gait;
  SteeringMemory steering;
  BalanceMemory balance;
  FelMemory fel;
  /// This tick's outputs, for viewers and tests.
  PoseTargets pose;                ///< the targets the servos tracked (the "ghost" pose)
  double tracking_error_sq = 0.0;  ///< mean squared orientation error of the tracked joints [rad²]
};

}  // namespace soccerbiped
