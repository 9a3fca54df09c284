#pragma once
/// @file
/// The walk scenario runner: a world, the character, the walk controller and
/// timed events (pushes, turns, speed changes), run for a duration and
/// summarised in the report of DESIGN.md (schema "soccerbiped.report/1").
/// Every example program and scenario test runs through here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/backend_registry.hpp"
#include "soccerbiped/character_model.hpp"
#include "soccerbiped/walk_controller.hpp"
#include "soccerbiped/walk_controller_def.hpp"
#include "soccerbiped/world_config.hpp"

namespace soccerbiped {

/// A force on the torso's COM [N], world frame, from `start` for `duration` [s].
struct Push {
  double start = 0.0;
  double duration = 0.2;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
};

/// From `time` [s] on, walk with this heading [rad] / speed [m/s].
struct HeadingEvent { double time = 0.0; double heading = 0.0; };
struct SpeedEvent { double time = 0.0; double speed = 0.0; };
struct LateralEvent { double time = 0.0; double lateral_speed = 0.0; };

struct WalkScenario {
  std::string name = "walk";
  std::string backend = "ode";
  double dt = 1.0 / 2000.0;   ///< [s]
  double duration = 20.0;     ///< simulated time [s]
  std::uint32_t seed = 0;
  WorldConfig world;
  CharacterModel character;   ///< empty: the default biped
  std::optional<WalkControllerDef> controller;  ///< empty: the default walk
  WalkCommand command;        ///< at t = 0 (speed defaults to the controller's)
  std::optional<double> speed;  ///< overrides the controller's default speed
  std::vector<HeadingEvent> headings;
  std::vector<SpeedEvent> speeds;
  std::vector<LateralEvent> lateral_speeds;
  std::vector<Push> pushes;
  /// Requested footsteps, one per step, taken in order by the steps that start
  /// after `footstep_plan_start` [s]: x forward of the stance ankle, y its
  /// lateral distance toward the swing side (so a plan reads the same for
  /// either foot) [m], in the character frame.
  std::vector<Eigen::Vector2d> footstep_plan;
  double footstep_plan_start = 5.0;
  /// Velocity every body starts with [m/s], W: forward and toward the first
  /// stance foot, so the first step starts like a step in progress.
  Eigen::Vector3d initial_velocity_W{0.4, 0.25, 0.0};
  /// Multiplies every PD gain of the controller, the virtual torso's included.
  double gain_scale = 1.0;
  /// Overrides the controller's feedback error learning switch.
  std::optional<bool> fel;
  std::string fel_load_path;  ///< learned tables to start from (JSON); empty: none
  std::string fel_save_path;  ///< where to write the tables at the end; empty: none
  /// Tracking error is averaged from this time on [s] (after start-up and learning).
  double tracking_window_start = 20.0;
  bool stop_on_fall = true;
  std::string trace_path;     ///< CSV trace at 200 Hz; empty for none
};

/// One sample of the run at 10 Hz (kept in memory for tests and tools; not in
/// the JSON report).
struct WalkSample {
  double time = 0.0;
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  double heading = 0.0;       ///< pelvis heading [rad]
};

struct Footstep {
  double time = 0.0;
  int side = 0;               ///< 0 left, 1 right: the new stance foot
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< its ankle [m]
  std::optional<Eigen::Vector3d> target_W;        ///< the requested landing point, if one was
};

struct ScenarioReport {
  std::string scenario, backend;
  std::uint32_t seed = 0;
  double dt = 0.0, sim_time = 0.0, wall_time = 0.0, real_time_factor = 0.0;
  std::int64_t steps = 0;     ///< physics steps
  bool success = false, fell = false;
  std::optional<double> fall_time;
  std::string fall_reason;
  Eigen::Vector3d biped_start = Eigen::Vector3d::Zero(), biped_end = Eigen::Vector3d::Zero();
  double distance = 0.0, mean_speed = 0.0;
  int steps_taken = 0;        ///< footsteps
  double final_heading = 0.0;
  /// RMS joint orientation tracking error from tracking_window_start on [rad].
  double tracking_error_rms = 0.0;
  std::vector<std::string> warnings;
  std::vector<WalkSample> samples;
  std::vector<Footstep> footsteps;

  /// Mean horizontal speed of the COM along `heading` over [t0, t1] [m/s].
  double mean_speed_along(double heading, double t0, double t1) const;
};

/// Runs the scenario. Throws DataError for bad input (unknown backend, a
/// controller that does not fit the character, dt ≤ 0, ...).
ScenarioReport run_walk_scenario(const WalkScenario& scenario, const BackendRegistry& backends);

/// The report as one JSON object (schema "soccerbiped.report/1").
std::string report_to_json(const ScenarioReport& report);

}  // namespace soccerbiped
