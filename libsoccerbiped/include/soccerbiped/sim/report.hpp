#pragma once
/// @file
/// The report of one run (schema "soccerbiped.report/1"): outcome,
/// walk, ball, goal, kick and taps, and the samples tools plot from.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/soccer/ball_contact.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/kick_record.hpp"

namespace soccerbiped {

/// One sample of the run at 10 Hz (kept in memory for tests and tools; not in
/// the JSON report).
struct WalkSample {
  double time = 0.0;
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  double heading = 0.0;       ///< pelvis heading [rad]
  std::optional<Eigen::Vector3d> p_WBall;  ///< ball centre, if there is a ball [m]
};

/// The ball's part of the report.
struct BallReport {
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();  ///< [m], W
  double max_speed = 0.0;     ///< [m/s]
  int touches = 0;            ///< character–ball contact events (0.05 s apart at least)
  std::optional<double> first_touch_time;
  /// Largest horizontal ball–COM distance from the first touch to the goal (or the end) [m].
  double max_distance_from_com = 0.0;
  /// Mean horizontal ball speed toward the goal from the first touch to the goal [m/s].
  double mean_speed_after_first_touch = 0.0;
  double distance_travelled = 0.0;  ///< start to end, horizontal [m]
};

struct GoalReport {
  bool scored = false;
  std::optional<double> time;
  std::optional<Eigen::Vector3d> crossing;  ///< where the ball crossed the goal plane [m]
  /// Signed distance of the crossing from the mouth's centre along the goal line [m].
  std::optional<double> lateral_miss;
};


struct Footstep {
  double time = 0.0;
  int side = 0;               ///< 0 left, 1 right: the new stance foot
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< its ankle [m]
  std::optional<Eigen::Vector3d> target_W;        ///< the requested landing point, if one was
};

struct ScenarioReport {
  std::string scenario, backend;
  std::string contact = "engine";  ///< the feet's ground contact model: engine or penalty
  std::uint32_t seed = 0;
  double dt = 0.0, sim_time = 0.0, wall_time = 0.0, real_time_factor = 0.0;
  std::int64_t steps = 0;     ///< physics steps
  bool success = false, fell = false;
  std::optional<double> fall_time;
  std::string fall_reason;
  /// Set when the physics blew up and blow_up_is_error was off: what and when.
  std::optional<std::string> simulation_error;
  Eigen::Vector3d biped_start = Eigen::Vector3d::Zero(), biped_end = Eigen::Vector3d::Zero();
  double distance = 0.0, mean_speed = 0.0;
  int steps_taken = 0;        ///< footsteps
  double final_heading = 0.0;
  /// RMS joint orientation tracking error from tracking_window_start on [rad].
  double tracking_error_rms = 0.0;
  std::vector<std::string> warnings;
  std::vector<WalkSample> samples;
  std::vector<Footstep> footsteps;
  std::optional<BallReport> ball;
  std::optional<GoalReport> goal;
  std::optional<KickRecord> kick;
  std::optional<GoalDef> goal_def;       ///< the goal as placed (for plots)
  std::optional<Eigen::Vector2d> goal_normal_W;
  int re_approaches = 0, taps = 0;
  std::vector<KickRecord> tap_launches;  ///< dribble: every tap that touched the ball, in order
  std::vector<BallContact> unplanned_contacts;  ///< every foot–ball contact no kick, tap or touch planned

  /// Mean horizontal speed of the COM along `heading` over [t0, t1] [m/s].
  double mean_speed_along(double heading, double t0, double t1) const;
};

}  // namespace soccerbiped
