#include "soccerbiped/model/penalty_contact.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {
namespace {

void require_non_negative(const char* source, const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw DataError(source, field, fmt::format("must be a finite number >= 0, got {}", value));
}

}  // namespace

void PenaltyContactParams::validate(const char* source) const {
  require_non_negative(source, "k_normal", k_normal);
  if (!(k_normal > 0.0)) throw DataError(source, "k_normal", "must be > 0: a zero spring holds nothing up");
  require_non_negative(source, "d_normal", d_normal);
  require_non_negative(source, "mu", mu);
  require_non_negative(source, "k_tangent", k_tangent);
  require_non_negative(source, "d_tangent", d_tangent);
}

Eigen::Vector3d penalty_contact_force(const PenaltyContactParams& params, const Eigen::Vector3d& p_W,
                                      const Eigen::Vector3d& v_W, PenaltyPointMemory* memory) {
  const double depth = -p_W.z();  // [m], > 0 below the plane
  if (depth <= 0.0) {
    memory->touching = false;  // lift-off releases the anchor
    return Eigen::Vector3d::Zero();
  }
  if (!memory->touching) {
    memory->touching = true;
    memory->anchor_W = p_W.head<2>();
  }
  const double depth_rate = -v_W.z();
  const double f_n = std::max(0.0, params.k_normal * depth + params.d_normal * depth_rate);

  Eigen::Vector2d f_t = -params.k_tangent * (p_W.head<2>() - memory->anchor_W) - params.d_tangent * v_W.head<2>();
  const double limit = params.mu * f_n;
  if (f_t.norm() > limit) {
    // Slip: the force lies on the cone, along the stuck force's direction,
    // and the anchor follows so that the spring alone would give it.
    f_t *= limit / f_t.norm();
    if (params.k_tangent > 0.0)
      memory->anchor_W = p_W.head<2>() + (f_t + params.d_tangent * v_W.head<2>()) / params.k_tangent;
  }
  return {f_t.x(), f_t.y(), f_n};
}

bool penalty_contact_stable(const PenaltyContactParams& params, double mass, double dt) {
  if (!(mass > 0.0) || !(dt > 0.0)) return false;
  const auto stable = [&](double k, double d) { return std::sqrt(k / mass) * dt < 2.0 && d * dt / mass < 2.0; };
  return stable(params.k_normal, params.d_normal) && stable(params.k_tangent, params.d_tangent);
}

}  // namespace soccerbiped
