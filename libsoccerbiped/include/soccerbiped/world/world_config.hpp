#pragma once
/// @file
/// Physical settings of a world, shared by every backend.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "soccerbiped/world/contact_material.hpp"

namespace soccerbiped {

struct WorldConfig {
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.8};   ///< [m/s²]
  bool ground = true;                          ///< the field: the plane z = 0
  /// Character contacts: k 2e6 N/m, c 4000 N·s/m (ERP 0.2, CFM 2e-4 at 2 kHz).
  ContactMaterial character_ground{0.4, 0.0, 0.1, 2e6, 4e3};
  ContactMaterial character_other{0.4, 0.0, 0.1, 2e6, 4e3};   ///< character vs character or static box
  /// Ball contacts are stiff: a soft contact would eat the bounce of a 0.4 kg
  /// ball (ODE at CFM 2e-4 turns a bounce of 0.65 into a measured 0.41).
  /// k 4e8 N/m, c 8e5 N·s/m (ERP 0.2, CFM 1e-6 at 2 kHz).
  ContactMaterial ball_ground{0.4, 0.65, 0.1, 4e8, 8e5};
  /// Ball–character contacts recover penetration gently (k 4e7 N/m, c 9.8e5
  /// N·s/m: ERP 0.02 at 2 kHz): a kicking toe sinks millimetres into the ball
  /// per step, and the bounce, not the recovery, should set the launch. ODE
  /// takes the larger of the two targets, Bullet adds them for a multibody
  /// contact; at ERP 0.2 Bullet launched the ball up to 20% faster than ODE
  /// from the same approach, at 0.02 within 2%.
  ContactMaterial ball_character{0.5, 0.65, 0.1, 4e7, 9.8e5};
  ContactMaterial ball_other{0.4, 0.65, 0.1, 4e8, 8e5};       ///< ball vs static box (posts, bar)
  /// Iterations of an iterative contact solver (Bullet, MuJoCo; ODE with iterative_solver).
  int solver_iterations = 50;
  /// ODE: solve contacts and joints iteratively (dWorldQuickStep, solver_iterations
  /// sweeps) instead of exactly (dWorldStep): cheaper per step, less exact. The
  /// other engines' solvers are iterative already; they ignore it.
  bool iterative_solver = false;
  /// Seed for any engine-internal randomness (ODE's constraint order); reset with the world.
  std::uint32_t seed = 0;

  /// Throws DataError (source "world config") naming the first bad field.
  void validate() const;
};

}  // namespace soccerbiped
