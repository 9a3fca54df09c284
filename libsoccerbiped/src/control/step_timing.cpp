#include "soccerbiped/control/step_timing.hpp"

#include <Eigen/LU>
#include <limits>

namespace soccerbiped {

double step_timing_cost(const StepTimingProblem& p, const Eigen::Vector2d& u, double tau) {
  const Eigen::Vector2d b = p.a * tau - u;
  return p.w_u.dot((u - p.u_nom).cwiseAbs2()) + p.w_tau * (tau - p.tau_nom) * (tau - p.tau_nom) +
         p.w_b * (b - p.b_nom).squaredNorm();
}

StepTimingSolution solve_step_timing(const StepTimingProblem& p) {
  // Normal equations H·z = h of z = (u_x, u_y, τ).
  Eigen::Matrix3d H;
  H << p.w_u.x() + p.w_b, 0.0, -p.w_b * p.a.x(),  //
      0.0, p.w_u.y() + p.w_b, -p.w_b * p.a.y(),   //
      -p.w_b * p.a.x(), -p.w_b * p.a.y(), p.w_tau + p.w_b * p.a.squaredNorm();
  Eigen::Vector3d h;
  h << p.w_u.cwiseProduct(p.u_nom) - p.w_b * p.b_nom, p.w_tau * p.tau_nom + p.w_b * p.a.dot(p.b_nom);
  const Eigen::Vector3d lower(p.u_min.x(), p.u_min.y(), p.tau_min);
  const Eigen::Vector3d upper(p.u_max.x(), p.u_max.y(), p.tau_max);

  StepTimingSolution best;
  best.cost = std::numeric_limits<double>::infinity();
  // Face 0 (every unknown free) is the unconstrained minimiser: when it is
  // inside the bounds no other face can cost less (the cost is convex), and
  // that is the common case, so the other 26 are tried only when it is not.
  for (int face = 0; face < 27; ++face) {
    // Each unknown: 0 free, 1 at its lower bound, 2 at its upper bound.
    Eigen::Matrix3d A = H;
    Eigen::Vector3d rhs = h;
    int code = face;
    for (int i = 0; i < 3; ++i, code /= 3) {
      if (code % 3 == 0) continue;
      A.row(i).setZero();
      A(i, i) = 1.0;
      rhs[i] = code % 3 == 1 ? lower[i] : upper[i];
    }
    const Eigen::Vector3d z = A.inverse() * rhs;  // closed form; A is never singular (H is positive definite)
    const double slack = 1e-12;
    if (((z - lower).array() < -slack).any() || ((z - upper).array() > slack).any()) continue;
    const double cost = step_timing_cost(p, z.head<2>(), z[2]);
    if (cost < best.cost) {
      best.cost = cost;
      best.u = z.head<2>();
      best.tau = z[2];
    }
    if (face == 0) break;  // feasible and unconstrained: the minimum
  }
  best.b = p.a * best.tau - best.u;
  return best;
}

}  // namespace soccerbiped
