#pragma once
/// @file
/// Steering and step corrections: the heading reference turns toward the
/// command at a bounded rate; the speed schedule gives the step duration
/// scale and v_des; after each step the speed and sideways corrections are
/// integrated from how far the COM went.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/model/character_state.hpp"

namespace soccerbiped {

struct SteeringMemory {
  double heading_reference = 0.0;  ///< [rad]
  bool heading_initialised = false;
  double v_des = 0.0;              ///< this tick's sagittal desired velocity [m/s]
  double speed_correction = 0.0;   ///< per-step integrator [m/s]
  double lateral_correction = 0.0; ///< per-step integrator [m/s]
  double last_step_lateral = 0.0;  ///< the last step's sideways speed [m/s]
};

/// The heading frame and the swing leg's frame this tick.
struct HeadingFrames {
  double heading = 0.0;            ///< pelvis heading [rad]
  Eigen::Quaterniond q_WC;         ///< heading frame
  Eigen::Quaterniond q_WCsw;       ///< leads q_WC toward the reference by ≤ swing_frame_lead
};

/// One finished step, for the corrections.
struct FinishedStep {
  int steps_taken = 0;             ///< before this one
  double time = 0.0;               ///< its duration [s]
  Eigen::Vector3d p_WComStart = Eigen::Vector3d::Zero();  ///< COM at its start [m]
  double heading_start = 0.0;      ///< pelvis heading at its start [rad]
};

class Steering {
 public:
  Steering(const SteeringDef& def, double dt) : def_(def), dt_(dt) {}

  /// Turns the heading reference toward command.heading by at most heading_rate·dt.
  HeadingFrames update_heading(double pelvis_heading, const WalkCommand& command, SteeringMemory& memory) const;
  /// v_des = schedule(speed) + the speed correction; stored in memory.v_des.
  double desired_velocity(const WalkCommand& command, SteeringMemory& memory) const;
  /// The schedule's duration scale for a commanded speed.
  double duration_scale(double speed) const;
  /// After a step: integrates the speed and sideways corrections (from the third step on).
  void end_step(const CharacterState& state, double pelvis_heading, const WalkCommand& command,
                const FinishedStep& step, SteeringMemory& memory) const;

 private:
  SteeringDef def_;
  double dt_;
};

}  // namespace soccerbiped
