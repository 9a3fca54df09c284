#pragma once
/// @file
/// The contact law of one pair of object kinds, in engine-neutral terms, and
/// the soft-constraint form that ODE and Bullet take it in.

namespace soccerbiped {

/// What a contact should do, not how an engine gets there: Coulomb friction,
/// a restitution, and the normal spring–damper that sets how far objects sink
/// into each other (a load F sinks F/k) and how fast they come back. Each
/// backend maps these to its own parameters (see its header); the contract
/// suite checks the behaviour (bounce height, rest, rolling distance, friction).
struct ContactMaterial {
  double friction = 0.4;         ///< Coulomb coefficient μ
  double restitution = 0.0;      ///< normal coefficient of restitution
  double bounce_velocity = 0.1;  ///< [m/s] approach speed below which restitution is 0 (engines with a threshold)
  double stiffness = 2e6;        ///< normal spring k [N/m]
  double damping = 4e3;          ///< normal damper c [N·s/m]
};

/// A contact as a soft constraint at step `dt` [s]: the fraction of the
/// penetration removed per step (ERP) and the constraint-force mixing (CFM)
/// that make it the spring–damper (k, c): ERP = dt·k/(dt·k + c),
/// CFM = 1/(dt·k + c) (ODE's manual, "How to use ERP and CFM").
struct SoftConstraint {
  double erp = 0.2;
  double cfm = 2e-4;
};
SoftConstraint soft_constraint(const ContactMaterial& material, double dt);

}  // namespace soccerbiped
