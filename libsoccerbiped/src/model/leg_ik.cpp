#include "soccerbiped/model/leg_ik.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

LegGeometry leg_geometry(const CharacterModel& model, int hip, int knee, int ankle) {
  const JointDef& h = model.joints.at(hip);
  const JointDef& k = model.joints.at(knee);
  const JointDef& a = model.joints.at(ankle);
  if (k.type != JointType::kHinge || k.parent != h.child || a.parent != k.child)
    throw DataError("leg ik", h.name, "needs hip → knee (hinge) → ankle in a chain");
  const Eigen::Vector3d thigh = k.anchor_P - h.anchor_C;  // in the thigh frame
  if (thigh.head<2>().norm() > 1e-6 * thigh.norm() || thigh.z() >= 0)
    throw DataError("leg ik", k.name, "the thigh must hang along -z in the zero pose");
  if (!k.axes[0].isApprox(Eigen::Vector3d::UnitY(), 1e-9))
    throw DataError("leg ik", k.name, "the knee must bend about +y");
  LegGeometry g;
  g.thigh = thigh.norm();
  g.shank_S = a.anchor_P - k.anchor_C;
  return g;
}

LegIkSolution solve_leg_ik(const LegGeometry& leg, const Eigen::Vector3d& p_HA_F) {
  LegIkSolution s;
  const double l1 = leg.thigh;
  const double l2 = leg.shank_S.norm();
  const double reach_max = l1 + l2 - 1e-4;
  const double reach_min = std::abs(l1 - l2) + 0.05;
  double d = p_HA_F.norm();
  if (d > reach_max || d < reach_min) s.reachable = false;
  d = std::clamp(d, reach_min, reach_max);
  const Eigen::Vector3d r = p_HA_F.norm() > 1e-9 ? Eigen::Vector3d(p_HA_F.normalized()) : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());

  // Knee: the interior angle γ of the hip-knee-ankle triangle; the shank's
  // zero-pose forward tilt δ needs that much more flexion.
  const double cos_gamma = std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0);
  const double delta = std::atan2(leg.shank_S.x(), -leg.shank_S.z());
  s.knee = (M_PI - std::acos(cos_gamma)) + delta;

  // Thigh: rotated forward of the hip→ankle line by α, in the plane whose
  // normal is F's +y made perpendicular to that line.
  const double cos_alpha = std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0);
  const double alpha = std::acos(cos_alpha);
  Eigen::Vector3d n = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(r) * r;
  n = n.norm() > 1e-9 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d(Eigen::Vector3d::UnitX().cross(r).normalized());
  const Eigen::Vector3d u = Eigen::AngleAxisd(-alpha, n) * r;  // thigh direction, hip to knee
  Eigen::Vector3d knee_axis = n - n.dot(u) * u;
  knee_axis.normalize();
  Eigen::Matrix3d m;
  m.col(0) = knee_axis.cross(-u);
  m.col(1) = knee_axis;
  m.col(2) = -u;
  s.q_FT = Eigen::Quaterniond(m).normalized();
  return s;
}

}  // namespace soccerbiped
