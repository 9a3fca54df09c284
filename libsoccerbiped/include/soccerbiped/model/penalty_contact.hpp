#pragma once
/// @file
/// The seed's foot contact (§V): a spring-and-damper penalty force at points
/// of the feet against the field plane z = 0, with Coulomb friction from a
/// tangential spring anchored where the point touched down. Computed by the
/// core, so it is the same law on every engine. The points are character
/// data (BodyDef::contact_points_B); PenaltyGround (world/) applies the law.

#include <Eigen/Core>

namespace soccerbiped {

/// One contact point's law. The stiffness is the seed's J2D monitor points'
/// (1e5 N/m per point); the damping is far below J2D's 6000 N·s/m, which J2D
/// ran at 20 kHz: an explicit step of 1/2000 s holds only d·dt/m < 2, and a
/// point of a foot carries 0.2 kg of it. The tangential spring is softer
/// still: at k_t 1e5, d_t 800 (d·dt/m = 2) the feet chattered and the walk
/// fell within 4 s on both engines; at 5e4 / 300 it walks as on engine contact.
struct PenaltyContactParams {
  double k_normal = 1e5;        ///< [N/m] per point
  double d_normal = 500.0;      ///< [N·s/m]
  /// Coulomb coefficient of the cone at each point: SIMBICON's (Cartwheel-3D's
  /// feet, 0.8). At the field's 0.4 — which the engines apply as a friction box
  /// on up to four contacts per foot — single points slipped at heel strike and
  /// push recovery fell to a third (libsoccerbiped/docs/experiments.md).
  double mu = 0.8;
  double k_tangent = 5e4;       ///< [N/m] of the anchor spring
  double d_tangent = 300.0;     ///< [N·s/m]

  /// Throws DataError (source `source`, path = the field) for a negative or
  /// non-finite value, or a zero normal stiffness.
  void validate(const char* source) const;
};

/// What a point remembers between steps.
struct PenaltyPointMemory {
  bool touching = false;
  Eigen::Vector2d anchor_W = Eigen::Vector2d::Zero();  ///< where the tangential spring is tied [m], W (x, y)
};

/// The force [N], W, the ground exerts on a point at p_W [m] moving with v_W
/// [m/s]: zero above the plane; below it f_n = max(0, k·δ + d·δ̇) with
/// penetration δ = −z and δ̇ = −v_z (never a pull), and a tangential force
/// −k_t·(p − anchor) − d_t·v clipped to the cone |f_t| ≤ μ·f_n. On a slip the
/// anchor moves to where the spring alone gives the clipped force; on lift-off
/// it is released. Updates `memory`.
Eigen::Vector3d penalty_contact_force(const PenaltyContactParams& params, const Eigen::Vector3d& p_W,
                                      const Eigen::Vector3d& v_W, PenaltyPointMemory* memory);

/// Whether the normal and tangential spring-dampers are integrated stably by
/// an explicit step of dt [s] on a point carrying `mass` [kg]: ω·dt < 2 with
/// ω = √(k/m), and d·dt/m < 2, for each. (A run warns when not.)
bool penalty_contact_stable(const PenaltyContactParams& params, double mass, double dt);

}  // namespace soccerbiped
