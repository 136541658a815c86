#include "sim/pid_controller.hpp"

#include <algorithm>

#include "sim/units.hpp"

namespace sim {

std::unique_ptr<PidController> PidController::create(const PidParams& p, const CommandWindow& w,
                                                     Issues& issues) {
  const std::size_t before = issues.size();
  validate(p, issues);
  validate(w, issues);
  if (issues.size() != before) return nullptr;
  return std::unique_ptr<PidController>(new PidController(p, w));
}

void PidController::reset() noexcept {
  signals_.reset();
  status_ = ControllerStatus{};
}

RotorCommand PidController::update(double reference_rad, double measurement_rad,
                                   double dt_s) noexcept {
  const double e = rad_to_deg(reference_rad - measurement_rad);
  // Conditional integration: stop integrating while the output is saturated (anti-windup).
  signals_.update(e, dt_s, p_.rate_filter_s, p_.integral_limit_deg_s, !status_.saturated);
  const double u = p_.kp_us_per_deg * signals_.error + p_.ki_us_per_deg_s * signals_.integral +
                   p_.kd_us_s_per_deg * signals_.rate;
  const double u_clamped = std::clamp(u, -p_.limit_us, p_.limit_us);
  const double pct_per_us = 100.0 / (window_.high_us - window_.low_us);
  RotorCommand c;
  c.duty_pct[0] = p_.base_duty_pct[0] + u_clamped * pct_per_us;
  c.duty_pct[1] = p_.base_duty_pct[1] - u_clamped * pct_per_us;
  status_.error_deg = signals_.error;
  status_.error_rate_deg_s = signals_.rate;
  status_.error_integral_deg_s = signals_.integral;
  status_.saturated = u != u_clamped;
  for (int i = 0; i < 2; ++i) {
    status_.raw_duty_pct[i] = c.duty_pct[i];
    if (c.duty_pct[i] < 0.0 || c.duty_pct[i] > 100.0) status_.saturated = true;
    c.duty_pct[i] = std::clamp(c.duty_pct[i], 0.0, 100.0);
  }
  return c;
}

std::unique_ptr<Controller> PidController::clone() const {
  auto copy = std::unique_ptr<PidController>(new PidController(p_, window_));
  return copy;
}

void validate(const PidParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "kp_us_per_deg", p.kp_us_per_deg, -1e4, 1e4, "µs/°");
  check_range(issues, k + "ki_us_per_deg_s", p.ki_us_per_deg_s, -1e4, 1e4, "µs/(°·s)");
  check_range(issues, k + "kd_us_s_per_deg", p.kd_us_s_per_deg, -1e4, 1e4, "µs·s/°");
  check_range(issues, k + "limit_us", p.limit_us, 0.0, 1000.0, "µs");
  check_range(issues, k + "integral_limit_deg_s", p.integral_limit_deg_s, 0.0, 1e4, "deg·s");
  check_range(issues, k + "rate_filter_s", p.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, k + "base_duty1_pct", p.base_duty_pct[0], 0.0, 100.0, "%");
  check_range(issues, k + "base_duty2_pct", p.base_duty_pct[1], 0.0, 100.0, "%");
}

}  // namespace sim
