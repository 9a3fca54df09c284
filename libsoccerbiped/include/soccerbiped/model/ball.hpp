#pragma once
/// @file
/// The soccer ball: parameters, state and the rolling-resistance law that
/// every backend applies the same way.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/model/contact_forces.hpp"

namespace soccerbiped {

/// A size-5 football. The defaults mimic a ball on short grass.
struct BallParams {
  double mass = 0.425;     ///< [kg] (15 oz)
  double radius = 0.11;    ///< [m]
  /// Moment of inertia as a fraction of m·r²: 2/3 for a thin shell.
  double inertia_factor = 2.0 / 3.0;
  /// Rolling-resistance lever arm ρ [m]: the resisting torque is ρ·N. A rolling
  /// shell then decelerates at 0.6·ρ·g/r (0.535 m/s² for the defaults).
  double rolling_resistance = 0.01;

  double inertia() const { return inertia_factor * mass * radius * radius; }
};

/// Position, orientation and velocities of a ball. Spin is kept as given.
struct BallState {
  Eigen::Vector3d p_WBl = Eigen::Vector3d::Zero();            ///< centre [m], W
  Eigen::Quaterniond q_WBl = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WBl = Eigen::Vector3d::Zero();            ///< [m/s], W
  Eigen::Vector3d w_WBl = Eigen::Vector3d::Zero();            ///< [rad/s], W
  ContactForces contact;                                      ///< during the last step ("other": characters and boxes)
  /// Contact force from characters only [N], W (also in contact.from_other_W).
  Eigen::Vector3d from_character_W = Eigen::Vector3d::Zero();
};

/// A ball rolling without slip on the ground: v = ω × (r·ẑ). Handy for tests
/// and for releasing a rolling ball.
Eigen::Vector3d rolling_angular_velocity(const Eigen::Vector3d& v_W, double radius);

/// Rolling-resistance torque on a ball [N·m], W: −ρ·N along the horizontal part
/// of its angular velocity, limited so that one step of length `dt` cannot
/// reverse the rolling (the ball comes to rest instead of chattering).
/// `normal_force` is the ground's vertical force on the ball [N] (≥ 0).
/// Spin about the vertical is left alone.
Eigen::Vector3d rolling_resistance_torque(const BallParams& params, const Eigen::Vector3d& w_W,
                                          double normal_force, double dt);

}  // namespace soccerbiped
