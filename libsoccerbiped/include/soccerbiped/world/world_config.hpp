#pragma once
/// @file
/// Physical settings of a world, shared by every backend.

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace soccerbiped {

/// Contact law for one pair of object kinds. Backends map it to their own
/// parameters so that the measured behaviour is the same on every engine.
struct ContactMaterial {
  double friction = 0.4;         ///< Coulomb coefficient μ (per tangent direction: a friction box)
  double restitution = 0.0;      ///< normal coefficient of restitution
  double bounce_velocity = 0.1;  ///< [m/s] approach speed below which restitution is 0
  double erp = 0.2;              ///< contact error reduction per step
  double cfm = 2e-4;             ///< contact constraint-force mixing (softness) at the world step
};

struct WorldConfig {
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.8};   ///< [m/s²]
  bool ground = true;                          ///< the field: the plane z = 0
  ContactMaterial character_ground{0.4, 0.0, 0.1, 0.2, 2e-4};
  ContactMaterial character_other{0.4, 0.0, 0.1, 0.2, 2e-4};   ///< character vs character or static box
  /// Ball contacts are stiff: a soft contact would eat the bounce of a 0.4 kg
  /// ball (ODE at CFM 2e-4 turns a bounce of 0.65 into a measured 0.41).
  ContactMaterial ball_ground{0.4, 0.65, 0.1, 0.2, 1e-6};
  /// Ball–character contacts recover penetration gently (ERP 0.02): a kicking
  /// toe sinks millimetres into the ball per step, and the bounce, not the
  /// recovery, should set the launch. ODE takes the larger of the two targets,
  /// Bullet adds them for a multibody contact; at ERP 0.2 Bullet launched the
  /// ball up to 20% faster than ODE from the same approach, at 0.02 within 2%.
  ContactMaterial ball_character{0.5, 0.65, 0.1, 0.02, 1e-6};
  ContactMaterial ball_other{0.4, 0.65, 0.1, 0.2, 1e-6};       ///< ball vs static box (posts, bar)
  /// Iterations of an iterative contact solver (Bullet). ODE uses its direct solver.
  int solver_iterations = 50;
  /// Seed for any engine-internal randomness (ODE's constraint order); reset with the world.
  std::uint32_t seed = 0;

  /// Throws DataError (source "world config") naming the first bad field.
  void validate() const;
};

}  // namespace soccerbiped
