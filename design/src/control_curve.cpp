#include "design/control_curve.hpp"

#include <algorithm>

namespace design {

double ControlCurve::value(double e) const noexcept {
  if (points_.empty()) return 0.0;
  if (e <= points_.front().error_deg) return points_.front().duty_pct;
  if (e >= points_.back().error_deg) return points_.back().duty_pct;
  const auto hi = std::upper_bound(points_.begin(), points_.end(), e,
                                   [](double x, const CurvePoint& p) { return x < p.error_deg; });
  const CurvePoint& b = *hi;
  const CurvePoint& a = *(hi - 1);
  return a.duty_pct + (b.duty_pct - a.duty_pct) * (e - a.error_deg) / (b.error_deg - a.error_deg);
}

double ControlCurve::secant_slope(double lo, double hi) const noexcept {
  return hi > lo ? (value(hi) - value(lo)) / (hi - lo) : 0.0;
}

}  // namespace design
