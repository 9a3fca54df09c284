#pragma once
/// @file
/// The swing foot's path in task space: a minimum-jerk (quintic) segment from
/// where the path is now to where it should be, re-planned every tick over the
/// time left, so a target or a step time that changes mid-swing bends the path
/// smoothly instead of making it jump.

#include <Eigen/Core>

namespace soccerbiped {

/// A point of a path: position [m], velocity [m/s], acceleration [m/s²], W.
struct PathState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
};

/// The quintic from `from` to (p_end, v_end, zero acceleration) over
/// `duration` [s], evaluated `dt` [s] on. With duration ≤ dt: the end state.
PathState min_jerk_step(const PathState& from, const Eigen::Vector3d& p_end, const Eigen::Vector3d& v_end,
                        double duration, double dt);

/// The swing's height above the ground at step progress s = t/T in [0, 1]:
/// clearance·sin(π·s^shape) — up fast, down gently (shape < 1) — and its rate
/// d/ds. Past s = 1 it is 0.
double swing_height(double s, double clearance, double shape);
double swing_height_rate(double s, double clearance, double shape);

}  // namespace soccerbiped
