#include "sim/rotor.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

RotorParams default_rotor2() noexcept {
  RotorParams p;
  p.thrust_coeff_n_s2 *= 0.95;
  p.max_thrust_n *= 0.95;
  p.start_pulse_us += 15.0;
  return p;
}

double max_speed_rad_s(const RotorParams& p) noexcept {
  return std::sqrt(p.max_thrust_n / p.thrust_coeff_n_s2);
}

double throttle_fraction(double pulse_us, const RotorParams& p) noexcept {
  const double u = (pulse_us - p.start_pulse_us) / (p.full_pulse_us - p.start_pulse_us);
  return std::clamp(u, 0.0, 1.0);
}

double steady_speed_rad_s(double pulse_us, const RotorParams& p) noexcept {
  return steady_speed_rad_s(pulse_us, p, max_speed_rad_s(p));
}

double steady_speed_rad_s(double pulse_us, const RotorParams& p, double max_speed) noexcept {
  const double u = throttle_fraction(pulse_us, p);
  const double e = p.thrust_expo;
  return max_speed * std::sqrt((1.0 - e) * u + e * u * u);
}

double static_thrust_n(double pulse_us, const RotorParams& p) noexcept {
  return thrust_n(steady_speed_rad_s(pulse_us, p), p);
}

void validate(const RotorParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "thrust_coeff_n_s2", p.thrust_coeff_n_s2, 1e-6, 1e-4, "N/(rad/s)²");
  check_range(issues, k + "max_thrust_n", p.max_thrust_n, 1.0, 30.0, "N");
  check_range(issues, k + "thrust_expo", p.thrust_expo, 0.0, 1.0, "");
  check_range(issues, k + "start_pulse_us", p.start_pulse_us, 1000.0, 1300.0, "µs");
  check_range(issues, k + "full_pulse_us", p.full_pulse_us, 1500.0, 2100.0, "µs");
  check_range(issues, k + "tau_up_s", p.tau_up_s, 0.005, 0.5, "s");
  check_range(issues, k + "tau_down_s", p.tau_down_s, 0.005, 0.5, "s");
  if (!(p.full_pulse_us > p.start_pulse_us + 100.0)) {
    issues.push_back({k + "full_pulse_us", "must exceed start_pulse_us by more than 100 µs"});
  }
}

}  // namespace sim
