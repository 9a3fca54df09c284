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

#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"
#include "soccerbiped/soccer/strike_aim.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/world/world_config.hpp"

namespace soccerbiped {

/// A force on the torso's COM [N], world frame, from `start` for `duration` [s].
struct Push {
  double start = 0.0;
  double duration = 0.2;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
};

/// From `time` [s] on, walk with this heading [rad] / speed [m/s].
/// The commands a scenario accepts: forward speed in [0, kMaxWalkSpeed] and
/// sideways speed within ±kMaxLateralSpeed [m/s]. Beyond them no walk
/// controller of this character keeps its feet; the run would only fall.
constexpr double kMaxWalkSpeed = 3.0;
constexpr double kMaxLateralSpeed = 1.0;
/// Headings [rad] are accepted within ±kMaxHeading (two turns): any direction
/// is within one turn, and a larger number is most likely degrees.
constexpr double kMaxHeading = 4.0 * 3.14159265358979323846;
/// gain_scale is accepted in (0, kMaxGainScale].
constexpr double kMaxGainScale = 100.0;

struct HeadingEvent { double time = 0.0; double heading = 0.0; };
struct SpeedEvent { double time = 0.0; double speed = 0.0; };
struct LateralEvent { double time = 0.0; double lateral_speed = 0.0; };

/// What the biped is asked to do.
enum class ScenarioSkill { kWalk, kDribble, kKick };

/// A ball released at the start: centre on the ground at `p_W`, rolling with `v_W`.
struct BallRelease {
  Eigen::Vector2d p_W = Eigen::Vector2d(1.5, 0.0);  ///< [m], W
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();    ///< [m/s], W (rolling, spin to match)
};

/// Everything one run needs. (The name is historical: it runs dribbles and kicks too.)
struct WalkScenario {
  std::string name = "walk";
  ScenarioSkill skill = ScenarioSkill::kWalk;
  std::optional<BallRelease> ball;
  BallParams ball_params;
  std::optional<GoalDef> goal;
  /// Kick on an open field: where to kick toward [m], W, and how far [m].
  std::optional<Eigen::Vector2d> kick_target_W;
  std::optional<double> kick_distance;
  /// Skill parameters (empty: the built-in dribble.json / kick.json).
  std::optional<SoccerControllerDef> soccer;
  /// A soccer run ends this long after its outcome is decided (goal, or the
  /// kicked ball at rest) [s], and a kick run lasts at least this long after the kick.
  double linger = 3.0;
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
  /// A blown-up engine state (see check_blow_up) throws DataError("simulation",
  /// ...), which programs turn into exit 2. Off, the run ends there and the
  /// report says why (`simulation_error`, success false): a batch of random
  /// trials records the trial and goes on.
  bool blow_up_is_error = true;
  std::string trace_path;     ///< CSV trace at 200 Hz; empty for none
};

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

/// One dribble tap, struck as a gentle kick (DribbleDef::kick_taps), as it happened.
struct TapReport {
  double time = 0.0;              ///< first foot–ball contact [s]
  double com_speed = 0.0;         ///< walker's COM speed along the line as the tap step began [m/s]
  double strength = 0.0;          ///< the swing's strength
  double ball_speed = 0.0;        ///< largest ball speed within 0.1 s after contact [m/s]
  double launch_direction = 0.0;  ///< ball velocity heading at that speed [rad], W
};

struct GoalReport {
  bool scored = false;
  std::optional<double> time;
  std::optional<Eigen::Vector3d> crossing;  ///< where the ball crossed the goal plane [m]
  /// Signed distance of the crossing from the mouth's centre along the goal line [m].
  std::optional<double> lateral_miss;
};

struct KickReport {
  double time = 0.0;          ///< first foot–ball contact [s]
  double ball_speed = 0.0;    ///< largest ball speed within 0.1 s after contact [m/s]
  double foot_speed = 0.0;    ///< kicking toe speed at contact [m/s]
  double strength = 0.0;      ///< swing strength chosen for the commanded distance
  double com_speed = 0.0;     ///< walker's COM speed along the strike line as the kick step began [m/s]
  std::string leg;            ///< "left" or "right"
  StrikePoint strike_point;   ///< planned
  double contact_offset = 0.0;  ///< measured toe offset from the ball centre, + left [m]
  double launch_direction = 0.0;  ///< ball velocity heading right after the kick [rad]
  double toe_yaw = 0.0;           ///< kicking toe's heading at contact [rad]
  double toe_motion_direction = 0.0;  ///< heading of the toe's horizontal velocity at contact [rad]
  std::optional<double> rest_distance;  ///< kick point to where the ball came to rest [m]
  std::optional<double> commanded_distance;  ///< [m]
  bool walking_after = false; ///< no fall in the linger time after the kick
  int attempt = 1;            ///< which kick this is (a ball left short is kicked again)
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
  std::optional<KickReport> kick;
  std::optional<GoalDef> goal_def;       ///< the goal as placed (for plots)
  std::optional<Eigen::Vector2d> goal_normal_W;
  int re_approaches = 0, taps = 0;
  std::vector<TapReport> tap_launches;  ///< dribble: every tap that touched the ball, in order

  /// Mean horizontal speed of the COM along `heading` over [t0, t1] [m/s].
  double mean_speed_along(double heading, double t0, double t1) const;
};

/// Runs the scenario. Throws DataError for bad input (unknown backend, a
/// controller that does not fit the character, dt ≤ 0, ...).
ScenarioReport run_walk_scenario(const WalkScenario& scenario, const BackendRegistry& backends);

/// The report as one JSON object (schema "soccerbiped.report/1").
std::string report_to_json(const ScenarioReport& report);

}  // namespace soccerbiped
