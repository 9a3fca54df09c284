#pragma once
// A --trace CSV read back for replay. The trace holds the COM, the pelvis
// heading and height, the ankles, the vertical foot forces and the ball at
// 200 Hz — not the body poses — so a replay draws just those.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace soccerbiped::viewer {

/// One trace row.
struct TraceSample {
  double time = 0.0;                                  ///< [s]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();   ///< [m], W
  double heading = 0.0;                               ///< pelvis heading [rad], about z
  double pelvis_z = 0.0;                              ///< pelvis COM height [m]
  Eigen::Vector3d p_WAnkle[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< left, right [m], W
  double grf_z[2] = {0.0, 0.0};                       ///< vertical ground force on each foot [N]
  std::optional<Eigen::Vector3d> p_WBall;             ///< ball centre [m], W (empty: no ball)
  std::string task;                                   ///< task phase ("walk" for a plain walk)
};

struct Trace {
  std::string path;
  std::vector<TraceSample> samples;  ///< by increasing time

  /// The last sample at or before `time` (the first one before the start).
  const TraceSample& at(double time) const;
  double end_time() const { return samples.back().time; }
};

/// Reads a trace written by --trace. Throws DataError (source "--replay")
/// naming the file, and the line, for an unreadable file, a header without
/// the columns a replay needs, a malformed row or an empty trace.
Trace read_trace(const std::string& path);

}  // namespace soccerbiped::viewer
