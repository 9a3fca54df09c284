#pragma once
/// @file
/// What the balance strategies remember between ticks (part of WalkMemory).

#include <array>
#include <optional>

#include <Eigen/Core>

namespace soccerbiped {

/// SimbiconBalance's footstep timing: learned from every step, so the first
/// request finds them ready.
struct SimbiconFootstepMemory {
  double time_scale = 1.0;             ///< this step's time scale [1]
  double contact_time_ratio = 0.9;     ///< touch-down time over planned duration, learned [1]
  std::array<double, 2> landing_lead{0.15, 0.15};  ///< by side: ankle ahead of the COM at touch-down [m]
  double length_bias = 0.0;            ///< the timing model's length error, low-passed [m]
  double predicted_step_length = 0.0;  ///< by the timing model, at the step's start [m]
  double width_bias = 0.0;             ///< outward swing-hip roll, as a lateral distance [m]
};

struct BalanceMemory {
  /// This step's requested landing point for the swing ankle [m], W (set every tick).
  std::optional<Eigen::Vector3d> footstep_target_W;
  /// The request of the step that just ended (set at touch-down).
  std::optional<Eigen::Vector3d> last_footstep_target_W;
  SimbiconFootstepMemory simbicon;
};

}  // namespace soccerbiped
