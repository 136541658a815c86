#include "infer/paper_controller.hpp"

#include <stdexcept>

#include "sim/rotor.hpp"

namespace infer {

double design_thrust_ratio() {
  return sim::default_rotor2().max_thrust_n / sim::RotorParams{}.max_thrust_n;
}

design::Design paper_form(design::Design d) {
  for (design::RotorDesign& r : d.rotor) {
    r.rate_pct_per_deg_s = 0.0;
    r.integral_pct_per_deg_s = 0.0;
  }
  return d;
}

design::Design design_for(const design::Design& paper, double thrust_ratio) {
  design::Design d = paper;
  const double scale = (2.0 - thrust_ratio) / (2.0 - design_thrust_ratio());
  std::vector<design::CurvePoint> points = paper.rotor[1].curve.points();
  for (design::CurvePoint& p : points) p.duty_pct = 50.0 + scale * (p.duty_pct - 50.0);
  d.rotor[1].curve = design::ControlCurve(std::move(points));
  return d;
}

std::unique_ptr<sim::TskController> controller_for(const design::Design& paper,
                                                   double thrust_ratio) {
  const design::DesignResult r = design::run_design(design_for(paper, thrust_ratio));
  sim::Issues issues;
  std::unique_ptr<sim::TskController> c = sim::TskController::create(r.model, issues);
  if (c == nullptr)
    throw std::runtime_error(
        "the designed model is refused: " +
        (issues.empty() ? std::string("?") : issues.front().key + ": " + issues.front().message));
  return c;
}

}  // namespace infer
