#pragma once
/// @file
/// Step-timing adaptation (after Khadiv et al., "Walking control based on step
/// timing adaptation"): every tick, the next footstep u, the step's duration
/// through τ = e^{ωT}, and the DCM offset b at touch-down, from the measured DCM.
///
/// With the CoP held at the stance point u₀ the DCM ξ = c + ċ/ω runs
/// ξ(T) = u₀ + (ξ(t) − u₀)·e^{ω(T − t)}; at touch-down the offset is
/// b = ξ(T) − u. In coordinates relative to u₀, with a = (ξ(t) − u₀)·e^{−ωt}:
///   b = a·τ − u  (linear in u, τ, b).
/// The problem is
///   min  Σ_k α_u,k(u_k − u_nom,k)² + α_τ(τ − τ_nom)² + α_b‖a·τ − u − b_nom‖²
///   s.t. u in a box (step length and width), τ in [τ_min, τ_max].
/// With b eliminated it has three unknowns; it is solved exactly: the normal
/// equations on every face of the box (27 of them: each unknown free, at its
/// lower or at its upper bound), and the best of the feasible face minima is
/// the optimum (the cost is strictly convex). No allocation.

#include <Eigen/Core>

namespace soccerbiped {

struct StepTimingProblem {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();      ///< (ξ − u₀)·e^{−ωt} [m], frame S relative to u₀
  Eigen::Vector2d u_nom = Eigen::Vector2d::Zero();  ///< requested footstep [m], S relative to u₀
  Eigen::Vector2d b_nom = Eigen::Vector2d::Zero();  ///< wanted DCM offset at touch-down [m]
  double tau_nom = 1.0;                             ///< e^{ωT_nom}
  Eigen::Vector2d u_min = Eigen::Vector2d::Constant(-1e9), u_max = Eigen::Vector2d::Constant(1e9);  ///< [m]
  double tau_min = 1.0, tau_max = 1e9;
  Eigen::Vector2d w_u = Eigen::Vector2d::Ones();     ///< α_u per axis (along, across the step) (> 0)
  double w_tau = 1.0, w_b = 1.0;                    ///< α_τ, α_b (> 0)
};

struct StepTimingSolution {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();  ///< footstep [m], S relative to u₀
  double tau = 1.0;                             ///< e^{ωT}
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< DCM offset at touch-down: a·τ − u [m]
  double cost = 0.0;
};

/// The exact minimiser (see the file comment).
StepTimingSolution solve_step_timing(const StepTimingProblem& problem);
/// The cost of a candidate (for tests and diagnostics).
double step_timing_cost(const StepTimingProblem& problem, const Eigen::Vector2d& u, double tau);

}  // namespace soccerbiped
