#include "sim/pid_controller.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

namespace sim {

DifferentialRange differential_range(const double base_duty_pct[2], double limit_us,
                                     const CommandWindow& w) noexcept {
  DifferentialRange r;
  r.pct_per_us = 100.0 / (w.high_us - w.low_us);
  // Rotor 1 gets +u, rotor 2 gets −u: each bound is the tighter of the two rotors and the limit.
  r.hi_us = std::min(
      {limit_us, (100.0 - base_duty_pct[0]) / r.pct_per_us, base_duty_pct[1] / r.pct_per_us});
  r.lo_us = std::max(
      {-limit_us, -base_duty_pct[0] / r.pct_per_us, -(100.0 - base_duty_pct[1]) / r.pct_per_us});
  return r;
}

RotorCommand differential_command(const double base_duty_pct[2], double u_us,
                                  const DifferentialRange& r) noexcept {
  RotorCommand c;
  c.duty_pct[0] = std::clamp(base_duty_pct[0] + u_us * r.pct_per_us, 0.0, 100.0);
  c.duty_pct[1] = std::clamp(base_duty_pct[1] - u_us * r.pct_per_us, 0.0, 100.0);
  return c;
}

PidController::PidController(const PidParams& p, const CommandWindow& w)
    : p_(p), range_(differential_range(p.base_duty_pct, p.limit_us, w)) {}

std::unique_ptr<PidController> PidController::create(const PidParams& p, const CommandWindow& w,
                                                     Issues& issues) {
  const std::size_t before = issues.size();
  validate(p, issues);
  validate(w, issues);
  if (issues.size() != before) return nullptr;
  return std::unique_ptr<PidController>(new PidController(p, w));
}

void PidController::reset() noexcept {
  integral_ = derivative_ = previous_s_ = v_ = u_ = 0.0;
  has_previous_ = false;
  status_ = ControllerStatus{};
}

RotorCommand PidController::update(double reference_rad, double measurement_rad,
                                   double dt_s) noexcept {
  const double e = rad_to_deg(reference_rad - measurement_rad);
  const double y = rad_to_deg(measurement_rad);
  if (!std::isfinite(e) || !std::isfinite(y) || !(dt_s > 0.0)) {
    status_.fallback = true;  // hold the state and the last output
    return differential_command(p_.base_duty_pct, u_, range_);
  }
  status_.fallback = false;
  const double s = p_.derivative_on == DerivativeOn::Error ? e : -y;
  if (has_previous_) {
    const double den = p_.rate_filter_s + dt_s;
    derivative_ =
        p_.rate_filter_s / den * derivative_ + p_.kd_us_s_per_deg / den * (s - previous_s_);
  }
  previous_s_ = s;
  has_previous_ = true;

  const double previous_integral = integral_;
  const double p_term = p_.kp_us_per_deg * e;
  auto output = [&] { return p_term + p_.ki_us_per_deg_s * integral_ + derivative_; };
  integral_ += dt_s * e;
  v_ = output();
  u_ = std::clamp(v_, range_.lo_us, range_.hi_us);
  if (p_.antiwindup == AntiWindup::Clamp && v_ != u_ && e * (v_ - u_) > 0.0) {
    integral_ = previous_integral;  // integrating would push further into saturation
    v_ = output();
    u_ = std::clamp(v_, range_.lo_us, range_.hi_us);
  } else if (p_.antiwindup == AntiWindup::BackCalculation && p_.ki_us_per_deg_s != 0.0) {
    integral_ += dt_s / p_.tracking_time_s * (u_ - v_) / p_.ki_us_per_deg_s;
  }
  integral_ = std::clamp(integral_, -p_.integral_limit_deg_s, p_.integral_limit_deg_s);

  const RotorCommand c = differential_command(p_.base_duty_pct, u_, range_);
  status_.error_deg = e;
  status_.error_rate_deg_s = p_.kd_us_s_per_deg != 0.0 ? derivative_ / p_.kd_us_s_per_deg : 0.0;
  status_.error_integral_deg_s = integral_;
  status_.saturated = v_ != u_;
  status_.raw_duty_pct[0] = p_.base_duty_pct[0] + v_ * range_.pct_per_us;
  status_.raw_duty_pct[1] = p_.base_duty_pct[1] - v_ * range_.pct_per_us;
  return c;
}

std::unique_ptr<Controller> PidController::clone() const {
  return std::unique_ptr<PidController>(new PidController(*this));
}

void validate(const PidParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "kp_us_per_deg", p.kp_us_per_deg, -1e4, 1e4, "µs/°");
  check_range(issues, k + "ki_us_per_deg_s", p.ki_us_per_deg_s, -1e4, 1e4, "µs/(°·s)");
  check_range(issues, k + "kd_us_s_per_deg", p.kd_us_s_per_deg, -1e4, 1e4, "µs·s/°");
  check_range(issues, k + "limit_us", p.limit_us, 0.0, 1000.0, "µs");
  check_range(issues, k + "integral_limit_deg_s", p.integral_limit_deg_s, 0.0, 1e4, "deg·s");
  check_range(issues, k + "rate_filter_s", p.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, k + "tracking_time_s", p.tracking_time_s, 1e-3, 100.0, "s");
  check_range(issues, k + "base_duty1_pct", p.base_duty_pct[0], 0.0, 100.0, "%");
  check_range(issues, k + "base_duty2_pct", p.base_duty_pct[1], 0.0, 100.0, "%");
}

}  // namespace sim
