#pragma once
/// @file
/// The CSV trace of a run at 200 Hz (--trace): COM, heading, gait, foot
/// forces, ankles, ball and the task's view of the line of play.

#include <fstream>
#include <string>

#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/soccer/soccer_task.hpp"

namespace soccerbiped {

class TraceWriter {
 public:
  /// Opens `path` and writes the header; throws DataError ("--trace") if it cannot.
  TraceWriter(const std::string& path, const CharacterModel& model, const LegJoints& legs);

  /// One row; `ball` and `task` may be null. Throws DataError ("--trace")
  /// once a write has failed (a full disk, say).
  void write(double now, const CharacterState& state, const GaitStatus& gait, const BallState* ball,
             const SoccerTask* task);
  /// Writes out what is buffered; throws DataError ("--trace") if that fails.
  void flush();

 private:
  std::string path_;
  std::ofstream out_;
  int root_;
  LegJoints legs_;
};

}  // namespace soccerbiped
