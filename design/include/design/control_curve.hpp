// design/control_curve.hpp — a designer's control curve: the duty wanted at each error.
//
// Piecewise linear through points sorted by error, held flat beyond the first and last point
// (a rotor's duty does not keep growing past the outermost point the designer drew).
#ifndef DESIGN_CONTROL_CURVE_HPP
#define DESIGN_CONTROL_CURVE_HPP

#include <vector>

namespace design {

struct CurvePoint {
  double error_deg = 0.0;
  double duty_pct = 0.0;
};

class ControlCurve {
 public:
  ControlCurve() = default;
  /// Points must be sorted by strictly increasing error (checked by the design loader).
  explicit ControlCurve(std::vector<CurvePoint> points) : points_(std::move(points)) {}

  double value(double error_deg) const noexcept;
  /// Slope of the secant between two errors (the curve's mean slope over [lo, hi]).
  double secant_slope(double lo_deg, double hi_deg) const noexcept;
  const std::vector<CurvePoint>& points() const noexcept { return points_; }

 private:
  std::vector<CurvePoint> points_;
};

}  // namespace design

#endif  // DESIGN_CONTROL_CURVE_HPP
