#pragma once
/// @file
/// A one-dimensional Catmull-Rom curve over phase, clamped at its ends.

#include <utility>
#include <vector>

namespace soccerbiped {

/// Interpolates knots (t_i, v_i) with cubic Hermite segments whose tangents
/// are the Catmull-Rom finite differences (one-sided at the ends). Before the
/// first knot and after the last the curve holds the end value. An empty curve
/// is 0; a single knot is a constant.
class CatmullRomCurve {
 public:
  CatmullRomCurve() = default;
  /// `knots` sorted by strictly increasing t (checked by the loaders).
  explicit CatmullRomCurve(std::vector<std::pair<double, double>> knots);

  double evaluate(double t) const;
  bool empty() const { return t_.empty(); }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& values() const { return v_; }

 private:
  std::vector<double> t_;
  std::vector<double> v_;
};

}  // namespace soccerbiped
