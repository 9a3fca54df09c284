#include "soccerbiped/control/curve.hpp"

#include <algorithm>

namespace soccerbiped {

CatmullRomCurve::CatmullRomCurve(std::vector<std::pair<double, double>> knots) {
  t_.reserve(knots.size());
  v_.reserve(knots.size());
  for (const auto& [t, v] : knots) {
    t_.push_back(t);
    v_.push_back(v);
  }
}

double CatmullRomCurve::evaluate(double t) const {
  const std::size_t n = t_.size();
  if (n == 0) return 0.0;
  if (n == 1 || t <= t_.front()) return v_.front();
  if (t >= t_.back()) return v_.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double t0 = t_[i], t1 = t_[i + 1];
  const double h = t1 - t0;
  auto tangent = [&](std::size_t k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = std::min(k + 1, n - 1);
    return (v_[b] - v_[a]) / (t_[b] - t_[a]);
  };
  const double m0 = tangent(i) * h, m1 = tangent(i + 1) * h;
  const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v_[i] + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * v_[i + 1] +
         (s3 - s2) * m1;
}

}  // namespace soccerbiped
