#pragma once
/// @file
/// The gait's finite state machine: a state's phase grows by dt/T; it ends on
/// swing-foot contact (past min_phase) or when its time is up, and the next
/// state begins with the stance its rule gives.

#include <vector>

#include <Eigen/Core>

#include "soccerbiped/control/walk_controller_def.hpp"

namespace soccerbiped {

struct GaitMemory {
  Side stance = Side::kLeft;
  int state = 0;                   ///< index into WalkControllerDef::states
  double phase = 0.0;              ///< [0, 1], past 1 while waiting for touch-down
  int steps_taken = 0;             ///< stance changes
  double step_time = 0.0;          ///< time in this state [s]
  double planned_step_time = 0.0;  ///< this state's duration as planned this tick [s]
  Eigen::Vector3d p_WComStart = Eigen::Vector3d::Zero();  ///< COM as the state began [m], W
  double heading_start = 0.0;      ///< pelvis heading as it began [rad]
  Eigen::Vector3d last_footstep_W = Eigen::Vector3d::Zero();  ///< stance ankle at the last touch-down [m], W
};

class GaitFsm {
 public:
  explicit GaitFsm(const WalkControllerDef& def);

  GaitMemory initial_memory() const;
  const GaitStateDef& state(const GaitMemory& m) const { return states_[m.state]; }
  /// Advances by dt [s] with this tick's planned duration [s] and swing-foot
  /// vertical force [N]; true when the state ends. `wait_for_touchdown` lets a
  /// contact-ended state run to 1.5 T before time alone ends it.
  bool advance(GaitMemory& m, double dt, double duration, double swing_force_z, bool wait_for_touchdown) const;
  /// The stance the state's rule gives after `m`.
  Side next_stance(const GaitMemory& m) const;
  /// Enters the next state with stance `stance` (phase and step time from 0).
  void enter_next(GaitMemory& m, Side stance, const Eigen::Vector3d& p_WCom, double heading) const;

 private:
  std::vector<GaitStateDef> states_;
  int start_state_ = 0;
  Side start_stance_ = Side::kLeft;
  double contact_force_ = 20.0;  // [N]
};

}  // namespace soccerbiped
