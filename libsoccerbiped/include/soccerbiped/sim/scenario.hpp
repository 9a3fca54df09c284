#pragma once
/// @file
/// A scenario: what one run is made of — the world, the character, its walk
/// controller and skill, the ball and goal, and the timed events (pushes,
/// turns, speed changes, a footstep plan). ScenarioRun runs it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/control/walk_controller_def.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "soccerbiped/world/world_config.hpp"

namespace soccerbiped {

/// A force on the torso's COM [N], world frame, from `start` for `duration` [s].
struct Push {
  double start = 0.0;
  double duration = 0.2;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
};

/// A run's longest simulated time [s] (11.6 days) and its finest step [s]:
/// past these no use is served and the step count leaves every integer type.
constexpr double kMaxScenarioDuration = 1e6;
constexpr double kMinScenarioDt = 1e-6;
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
/// A plan's footsteps are accepted within a leg's reach: length (x) in
/// [kMinFootstepLength, kMaxFootstepLength], width (y) in [kMinFootstepWidth,
/// kMaxFootstepWidth] (narrower would cross the stance foot) [m], turns within
/// ±kMaxFootstepTurn [rad] per step. Anything else is a DataError, never a fall.
constexpr double kMinFootstepLength = -0.3, kMaxFootstepLength = 0.8;
constexpr double kMinFootstepWidth = 0.05, kMaxFootstepWidth = 0.5;
constexpr double kMaxFootstepTurn = 0.8;

/// From `time` [s] on, walk with this heading [rad] / speed [m/s].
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

/// Everything one run needs.
struct Scenario {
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
  /// The feet's ground contact: the engine's, or the seed's penalty model with
  /// the character's contact points and "penalty_contact" law.
  ContactModel contact = ContactModel::kEngine;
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
  /// Per plan step, how far its frame turns from the last one [rad], + left
  /// (empty: a straight plan). A step is laid out in the frame half-way through
  /// its turn; the landing foot takes the new heading, and so does the walk.
  std::vector<double> footstep_turns;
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

/// Throws DataError naming the field for a scenario no run can take (dt ≤ 0,
/// events before 0, speeds or headings out of range, a ball off any field, ...).
void validate_scenario(const Scenario& scenario);

}  // namespace soccerbiped
