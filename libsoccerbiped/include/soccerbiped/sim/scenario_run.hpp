#pragma once
/// @file
/// One scenario in progress, stepped a tick at a time. The loop is
///   read → command (skill or schedule) → compute → apply (+ pushes) → step,
/// then the recorders (walk, ball, goal, kicks, trace) and the termination
/// policy. run_scenario() steps it to the end; a viewer steps it frame by
/// frame and may push the biped or release a ball on the way.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_memory.hpp"
#include "soccerbiped/sim/ball_recorder.hpp"
#include "soccerbiped/sim/command_schedule.hpp"
#include "soccerbiped/sim/kick_recorder.hpp"
#include "soccerbiped/sim/report.hpp"
#include "soccerbiped/sim/scenario.hpp"
#include "soccerbiped/sim/termination.hpp"
#include "soccerbiped/sim/trace_writer.hpp"
#include "soccerbiped/sim/walk_recorder.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/soccer_task.hpp"
#include "soccerbiped/world/backend_registry.hpp"
#include "soccerbiped/world/penalty_ground.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped {

class ScenarioRun {
 public:
  /// Validates the scenario and builds its world. Throws DataError for bad input.
  ScenarioRun(const Scenario& scenario, const BackendRegistry& backends);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// Advances one physics tick (no-op once finished()).
  void step();
  /// True once the duration is over, the biped fell (with stop_on_fall), the
  /// physics blew up (blow_up_is_error off), or the soccer outcome is decided
  /// and its linger time has passed.
  bool finished() const { return finished_; }
  /// The report so far (complete once finished()). No side effects.
  ScenarioReport report() const;
  /// Writes the learned FEL tables (JSON); throws DataError ("--fel-save") if it cannot.
  void save_fel(const std::string& path) const;
  /// Writes out the trace, if one is kept; throws DataError ("--trace") if it cannot.
  void flush_trace();

  // Live access, e.g. for a viewer.
  double time() const;
  World& world() { return *world_; }
  const CharacterModel& model() const { return model_; }
  CharacterId character() const { return character_; }
  const CharacterState& state() const { return state_; }
  const WalkController& controller() const { return *controller_; }
  /// The walk's memory (gait, learned tables, this tick's targets).
  const WalkMemory& walk_memory() const { return walk_; }
  WalkMemory& walk_memory() { return walk_; }
  GaitStatus gait() const { return controller_->status(walk_); }
  const SoccerTask* task() const { return task_ ? &*task_ : nullptr; }
  std::optional<BallId> ball() const { return ball_; }
  const Goal* goal() const { return goal_ ? &*goal_ : nullptr; }
  const Scenario& scenario() const { return sc_; }
  /// The penalty ground (its points and their forces), or null with engine contact.
  const PenaltyGround* penalty_ground() const { return penalty_ ? &*penalty_ : nullptr; }

  /// Interactive events: a push on the torso from now, and a ball released
  /// (or moved) to `release`.
  void push(const Eigen::Vector3d& force_W, double duration);
  void release_ball(const BallRelease& release);

 private:
  void build_walker(const BackendRegistry& backends);
  void place_goal();
  void add_ball();
  void start_task();
  WalkCommand next_command(double t, const BallState& ball);
  void apply_pushes(double t);
  void record(double t, double now, const BallState* ball);
  void check_end(double now, const BallState* ball);
  /// Ends the run on a state that is no longer a simulation (a DataError if
  /// blow_up_is_error, else the report's simulation_error).
  void end_as_blown_up(double now, const std::string& what);
  std::optional<SoccerOutcome> soccer_outcome() const;
  void fill_ball_report(const WalkSample* last_sane, double sim_time, ScenarioReport* r) const;
  bool task_succeeded(const ScenarioReport& r) const;

  Scenario sc_;
  CharacterModel model_;
  std::unique_ptr<World> world_;
  CharacterId character_;
  std::unique_ptr<WalkController> controller_;
  WalkMemory walk_;
  std::optional<CommandSchedule> schedule_;
  ScheduleState schedule_state_;
  std::optional<SoccerTask> task_;
  std::optional<BallId> ball_;
  std::optional<Goal> goal_;
  std::optional<PenaltyGround> penalty_;
  CharacterState state_;
  std::vector<Eigen::Vector3d> tau_;
  std::vector<Push> live_pushes_;
  int torso_ = 0;
  Eigen::Vector3d p_WComStart_ = Eigen::Vector3d::Zero();
  std::vector<std::string> warnings_;

  // Recorders and the termination policy.
  WalkRecorder walk_recorder_{1, 0.0};
  std::optional<BallRecorder> ball_recorder_;
  std::optional<GoalRecorder> goal_recorder_;
  std::optional<KickRecorder> kick_recorder_;
  std::optional<TraceWriter> trace_;
  std::optional<Termination> termination_;
  std::int64_t tick_ = 0, trace_every_ = 1;
  bool finished_ = false;
  bool fell_ = false;
  std::optional<double> fall_time_;
  std::string fall_reason_;
  std::optional<std::string> simulation_error_;
  std::chrono::steady_clock::time_point wall_start_;
  std::optional<double> wall_at_finish_;  // [s]
};

/// Runs the scenario to the end (and saves the FEL tables if it asks to).
/// Throws DataError for bad input (unknown backend, a controller that does
/// not fit the character, dt ≤ 0, ...).
ScenarioReport run_scenario(const Scenario& scenario, const BackendRegistry& backends);

}  // namespace soccerbiped
