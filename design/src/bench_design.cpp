#include "design/bench_design.hpp"

#include <utility>
#include <vector>

#include "sim/rotor.hpp"

namespace design {

namespace {

// The curve's points moved away from `centre` by `scale`.
ControlCurve scaled(const ControlCurve& c, double centre, double scale) {
  std::vector<CurvePoint> points = c.points();
  for (CurvePoint& p : points) p.duty_pct = centre + scale * (p.duty_pct - centre);
  return ControlCurve(std::move(points));
}

}  // namespace

double reference_thrust_ratio() {
  return sim::default_rotor2().max_thrust_n / sim::RotorParams{}.max_thrust_n;
}

double thrust_ratio(const sim::SimConfig& bench) {
  return bench.rotor[1].max_thrust_n / bench.rotor[0].max_thrust_n;
}

Design for_thrust_ratio(const Design& d, double thrust_ratio) {
  Design out = d;
  const double scale = (2.0 - thrust_ratio) / (2.0 - reference_thrust_ratio());
  RotorDesign& r2 = out.rotor[1];
  r2.curve = scaled(r2.curve, 50.0, scale);
  if (!r2.rate_curve.points().empty()) r2.rate_curve = scaled(r2.rate_curve, 0.0, scale);
  r2.rate_pct_per_deg_s *= scale;
  r2.integral_pct_per_deg_s *= scale;
  return out;
}

DesignResult design_for_bench(const Design& d, const sim::SimConfig& bench) {
  return run_design(for_thrust_ratio(d, thrust_ratio(bench)));
}

}  // namespace design
