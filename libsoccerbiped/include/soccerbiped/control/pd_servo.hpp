#pragma once
/// @file
/// The parts of a proportional-derivative servo on orientations: gains, the
/// orientation error, and the stable (implicit-damping) law along one axis.
/// ServoBank runs them.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soccerbiped {

/// Gains of one joint servo.
struct PdGains {
  double kp = 300.0;  ///< [N·m/rad]
  double kd = 30.0;   ///< [N·m·s/rad]
};

/// How a PD torque is evaluated.
enum class PdMode {
  kExplicit,  ///< τ = kp·e + kd·(ω_des − ω): unstable on light bodies once kd·dt/I ≳ 2
  kStable,    ///< the same law evaluated at the end of the step (implicit in ω), stable for any gains
};

/// Rotation vector of the shortest rotation taking `from` to `to`, in the
/// frame both are expressed in: log(to · from⁻¹) [rad].
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to);

/// Stable PD along one axis with effective inertia `inertia` [kg·m²]: the
/// torque τ that satisfies τ = kp·(e − dt·ω⁺) + kd·(ω_des − ω⁺) with
/// ω⁺ = ω + dt·τ/I, i.e.
///   τ = (kp·e + kd·(ω_des − ω) − kp·dt·ω) / (1 + (kd + kp·dt)·dt/I).
/// It equals the explicit law as dt → 0 and stays stable for any gains.
double stable_pd_axis(const PdGains& gains, double error, double w, double w_des, double inertia,
                      double dt);

/// kd·dt/I, the explicit-PD stability ratio (unstable near 2, rings above ~1).
inline double explicit_pd_ratio(const PdGains& gains, double inertia, double dt) {
  return gains.kd * dt / inertia;
}

}  // namespace soccerbiped
