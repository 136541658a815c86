#include "sim/observer_feedback.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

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

ObserverFeedback::ObserverFeedback(const LinearGains& g, const ObserverLawParams& p,
                                   const CommandWindow& w)
    : n_(static_cast<int>(g.plant.a.rows())),
      integral_limit_(p.integral_limit_deg_s),
      rate_feedforward_(p.reference_rate_feedforward),
      range_(differential_range(p.base_duty_pct, p.limit_us, w)) {
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) phi_[i][j] = g.plant.a(i, j);
    gamma_[i] = g.plant.b(i, 0);
    l_[i] = g.l(i);
  }
  for (int i = 0; i <= n_; ++i) k_[i] = g.k(i);
  base_[0] = p.base_duty_pct[0];
  base_[1] = p.base_duty_pct[1];
}

void ObserverFeedback::reset() noexcept {
  for (double& x : x_) x = 0.0;
  z_ = u_ = previous_r_ = 0.0;
  started_ = false;
  status_ = ControllerStatus{};
}

RotorCommand ObserverFeedback::update(double reference_rad, double measurement_rad,
                                      double dt_s) noexcept {
  const double y = rad_to_deg(measurement_rad);
  const double r = rad_to_deg(reference_rad);
  if (!std::isfinite(y) || !std::isfinite(r) || !(dt_s > 0.0)) {
    status_.fallback = true;  // hold the state and the last output
    return differential_command(base_, u_, range_);
  }
  status_.fallback = false;
  double reference_rate = 0.0;
  if (!started_) {
    x_[0] = y;
    started_ = true;
  } else {
    if (rate_feedforward_) reference_rate = (r - previous_r_) / dt_s;
    double predicted[kMax] = {};
    for (int i = 0; i < n_; ++i) {
      predicted[i] = gamma_[i] * u_;
      for (int j = 0; j < n_; ++j) predicted[i] += phi_[i][j] * x_[j];
    }
    const double innovation = y - predicted[0];
    for (int i = 0; i < n_; ++i) x_[i] = predicted[i] + l_[i] * innovation;
  }

  previous_r_ = r;
  double v = -k_[0] * (x_[0] - r) - k_[1] * (x_[1] - reference_rate) - k_[n_] * z_;
  for (int i = 2; i < n_; ++i) v -= k_[i] * x_[i];
  u_ = std::clamp(v, range_.lo_us, range_.hi_us);
  double dz = dt_s * (y - r);
  if (v != u_ && -k_[n_] * dz * (v - u_) > 0.0) dz = 0.0;  // would deepen the saturation
  z_ = std::clamp(z_ + dz, -integral_limit_, integral_limit_);

  status_.error_deg = r - y;
  status_.error_rate_deg_s = -x_[1];
  status_.error_integral_deg_s = -z_;
  status_.saturated = v != u_;
  status_.raw_duty_pct[0] = base_[0] + v * range_.pct_per_us;
  status_.raw_duty_pct[1] = base_[1] - v * range_.pct_per_us;
  return differential_command(base_, u_, range_);
}

}  // namespace sim
