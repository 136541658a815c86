#include "sim/observer_feedback.hpp"

#include "sim/tsk_feedforward.hpp"

namespace sim {

void validate(const ObserverLawParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "observer_natural_freq_rad_s", p.observer_natural_freq_rad_s, 0.1, 1000.0,
              "rad/s");
  check_range(issues, k + "observer_damping", p.observer_damping, 0.05, 5.0, "");
  check_range(issues, k + "limit_us", p.limit_us, 0.0, 1000.0, "µs");
  check_range(issues, k + "integral_limit_deg_s", p.integral_limit_deg_s, 0.0, 1e4, "deg·s");
  check_range(issues, k + "base_duty1_pct", p.base_duty_pct[0], 0.0, 100.0, "%");
  check_range(issues, k + "base_duty2_pct", p.base_duty_pct[1], 0.0, 100.0, "%");
  check_range(issues, k + "reference_weight", p.reference_weight, 0.0, 1.0, "");
  check_range(issues, k + "feedforward_stiffness_scale", p.feedforward_stiffness_scale, 0.0, 10.0,
              "");
  check_range(issues, k + "feedforward_damping_scale", p.feedforward_damping_scale, 0.0, 10.0, "");
  check_range(issues, k + "feedforward_inertia_scale", p.feedforward_inertia_scale, 0.0, 10.0, "");
}

void reference_feedforward(const ObserverLawParams& p, const DesignPlant& plant, LinearGains& g) {
  inverse_feedforward_us(plant, g.feedforward_us);
  DesignPlant torque = plant;  // the lag state's reference: the torque the move needs
  torque.model_rotor_lag = false;
  inverse_feedforward_us(torque, g.lag_reference_us);
  const double scale[3] = {p.feedforward_stiffness_scale, p.feedforward_damping_scale,
                           p.feedforward_inertia_scale};
  for (int i = 0; i < 3; ++i) {
    g.feedforward_us[i] *= scale[i];
    g.lag_reference_us[i] *= plant.model_rotor_lag ? scale[i] : 0.0;
  }
}

std::vector<std::complex<double>> observer_poles(const ObserverLawParams& p, int states) {
  std::vector<std::complex<double>> s =
      pole_pair(p.observer_natural_freq_rad_s, p.observer_damping);
  if (states == 3) s.emplace_back(-p.observer_natural_freq_rad_s, 0.0);
  return s;
}

Eigen::VectorXd observer_gain(const StateSpace& plant, const std::vector<std::complex<double>>& z) {
  const auto n = plant.a.rows();
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(n);
  c(0) = 1.0;
  const Eigen::RowVectorXd l = ackermann(plant.a.transpose(), (c * plant.a).transpose(), z);
  Eigen::VectorXd column(l.size());  // (an explicit copy: GCC's null-dereference check
  for (Eigen::Index i = 0; i < l.size(); ++i) column(i) = l(i);  // misfires on l.transpose())
  return column;
}

control::StateFeedbackParams<double> state_feedback_law(const LinearGains& g,
                                                        const ObserverLawParams& p) {
  control::StateFeedbackParams<double> q;
  const int n = static_cast<int>(g.plant.a.rows());
  q.gains.states = n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) q.gains.phi[i][j] = g.plant.a(i, j);
    q.gains.gamma[i] = g.plant.b(i, 0);
    q.gains.l[i] = g.l(i);
  }
  for (int i = 0; i <= n; ++i) q.gains.k[i] = g.k(i);
  q.limit_us = p.limit_us;
  q.integral_limit_deg_s = p.integral_limit_deg_s;
  q.base_duty_pct[0] = p.base_duty_pct[0];
  q.base_duty_pct[1] = p.base_duty_pct[1];
  q.reference_rate_feedforward = p.reference_rate_feedforward;
  q.reference_weight = p.reference_weight;
  for (int i = 0; i < 3; ++i) {
    q.feedforward_us[i] = g.feedforward_us[i];
    q.lag_reference_us[i] = g.lag_reference_us[i];
  }
  return q;
}

ObserverFeedback::ObserverFeedback(const LinearGains& g, const ObserverLawParams& p,
                                   const CommandMapping& w)
    : law_(state_feedback_law(g, p),
           differential_range(p.base_duty_pct, p.limit_us, w).pct_per_us) {}

void ObserverFeedback::reset() noexcept {
  law_.reset();
  status_ = ControllerStatus{};
}

RotorCommand ObserverFeedback::update(double reference_rad, double measurement_rad,
                                      double dt_s) noexcept {
  const control::LawOutput<double> out = law_.update(reference_rad, measurement_rad, dt_s);
  return report(out, observer_signals(law_), status_);
}

}  // namespace sim
