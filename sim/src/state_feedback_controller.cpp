#include "sim/state_feedback_controller.hpp"

#include "sim/linear_factory.hpp"

namespace sim {

void validate(const StateFeedbackParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "natural_freq_rad_s", p.natural_freq_rad_s, 0.1, 200.0, "rad/s");
  check_range(issues, k + "damping", p.damping, 0.05, 5.0, "");
  check_range(issues, k + "lag_pole_rad_s", p.lag_pole_rad_s, 0.1, 500.0, "rad/s");
  check_range(issues, k + "integral_pole_rad_s", p.integral_pole_rad_s, 0.01, 200.0, "rad/s");
  validate(p.law, issues, prefix);
}

std::vector<std::complex<double>> requested_poles(const StateFeedbackParams& p, int plant_states) {
  std::vector<std::complex<double>> s = pole_pair(p.natural_freq_rad_s, p.damping);
  if (plant_states == 3) s.emplace_back(-p.lag_pole_rad_s, 0.0);
  s.emplace_back(-p.integral_pole_rad_s, 0.0);
  return s;
}

StateFeedbackDesign design_state_feedback(const StateFeedbackParams& p, const DesignPlant& plant,
                                          double ts_s, Issues& issues) {
  StateFeedbackDesign d;
  d.gains.plant = discretise_zoh(continuous_model(plant), ts_s);
  d.augmented = augment_integral(d.gains.plant, ts_s);
  d.poles = to_discrete(requested_poles(p, plant.states()), ts_s);
  d.gains.k = ackermann(d.augmented.a, d.augmented.b.col(0), d.poles);
  if (d.gains.k.size() == 0 || !d.gains.k.allFinite()) {
    issues.push_back({"controller.state_feedback",
                      "design failed: the design model is not controllable (check "
                      "controller.design.torque_gain_n_m_per_us and the base duties)"});
  }
  d.gains.l =
      observer_gain(d.gains.plant, to_discrete(observer_poles(p.law, plant.states()), ts_s));
  reference_feedforward(p.law, plant, d.gains);
  if (d.gains.l.size() == 0 || !d.gains.l.allFinite()) {
    issues.push_back({"controller.state_feedback.observer_natural_freq_rad_s",
                      "design failed: the observer's poles cannot be placed (not observable)"});
  }
  return d;
}

std::unique_ptr<StateFeedbackController> StateFeedbackController::create(
    const StateFeedbackParams& p, const DesignPlant& plant, const CommandMapping& w, double ts_s,
    Issues& issues) {
  StateFeedbackDesign d;
  const auto design = [&] { return design_state_feedback(p, plant, ts_s, issues); };
  if (!validate_and_design(p, w, issues, design, d)) return nullptr;
  const ObserverFeedback law(d.gains, p.law, w);
  return std::unique_ptr<StateFeedbackController>(new StateFeedbackController(std::move(d), law));
}

std::unique_ptr<Controller> StateFeedbackController::clone() const {
  auto c = std::unique_ptr<StateFeedbackController>(new StateFeedbackController(*this));
  c->reset();
  return c;
}

}  // namespace sim
