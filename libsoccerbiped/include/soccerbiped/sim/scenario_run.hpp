#pragma once
/// @file
/// One scenario in progress, stepped a tick at a time: the world, the biped,
/// its walk controller and (for soccer) the ball, the goal and the task state
/// machine. run_walk_scenario() steps it to the end; a viewer steps it frame
/// by frame and may push the biped or release a ball on the way.

#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/soccer/soccer_task.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/sim/walk_scenario.hpp"
#include "soccerbiped/world/world.hpp"

namespace soccerbiped {

class ScenarioRun {
 public:
  /// Validates the scenario and builds its world. Throws DataError for bad input.
  ScenarioRun(const WalkScenario& scenario, const BackendRegistry& backends);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// Advances one physics tick (no-op once finished()).
  void step();
  /// True once the duration is over, the biped fell (with stop_on_fall) or the
  /// soccer outcome is decided and its linger time has passed.
  bool finished() const { return finished_; }
  /// The report so far (complete once finished()).
  ScenarioReport report();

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
  const SoccerTask* task() const { return task_ ? &*task_ : nullptr; }
  std::optional<BallId> ball() const { return ball_; }
  const Goal* goal() const { return goal_ ? &*goal_ : nullptr; }
  const WalkScenario& scenario() const { return sc_; }

  /// Interactive events: a push on the torso from now, and a ball released
  /// (or moved) to `release`.
  void push(const Eigen::Vector3d& force_W, double duration);
  void release_ball(const BallRelease& release);

 private:
  void finish_report();

  WalkScenario sc_;
  CharacterModel model_;
  std::unique_ptr<World> world_;
  CharacterId character_;
  std::unique_ptr<WalkController> controller_;
  WalkMemory walk_;
  std::optional<SoccerTask> task_;
  std::optional<BallId> ball_;
  std::optional<Goal> goal_;
  std::optional<GoalJudge> judge_;
  CharacterState state_;
  std::vector<Eigen::Vector3d> tau_;
  WalkCommand command_;
  ScenarioReport r_;
  std::ofstream trace_;
  int torso_ = 0;
  std::int64_t i_ = 0, n_steps_ = 0, sample_every_ = 1, trace_every_ = 1;
  int last_steps_taken_ = 0;
  double tracking_sum_ = 0.0;
  std::int64_t tracking_n_ = 0;
  std::size_t next_heading_ = 0, next_speed_ = 0, next_footstep_ = 0, next_lateral_ = 0;
  bool plan_started_ = false;
  bool finished_ = false;
  bool report_done_ = false;
  std::optional<double> end_time_;     // soccer: stop at this time
  double last_touch_time_ = -1.0;
  bool ball_touching_ = false;
  std::optional<double> kick_contact_time_;
  std::size_t kicks_recorded_ = 0;
  std::size_t taps_recorded_ = 0;
  std::optional<double> ball_rest_time_;
  std::vector<Push> live_pushes_;
  std::chrono::steady_clock::time_point wall_start_;
  double wall_ = 0.0;
};

}  // namespace soccerbiped
