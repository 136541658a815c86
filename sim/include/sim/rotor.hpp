// sim/rotor.hpp — one ESC + BLDC motor + propeller (docs/plant.md §2.3, §4).
//
//   pulse (µs, already quantised and held by the ESC frame)
//   u    = clamp((pulse − start)/(full − start), 0, 1)        dead zone below `start`
//   ω_ss = ω_max·√((1 − e)·u + e·u²)                          static curve: thrust ∝ (1−e)u + eu²
//   ω'   = (ω_ss − ω)/τ,  τ = τ_up if ω_ss > ω else τ_down      first-order lag, asymmetric
//   F    = k_t·ω²,  ω_max = √(T_max/k_t)
#ifndef SIM_ROTOR_HPP
#define SIM_ROTOR_HPP

#include <string>

#include "sim/issue.hpp"

namespace sim {

struct RotorParams {
  double thrust_coeff_n_s2 = 1.53e-5;  ///< k_t [N/(rad/s)²], [1e-6, 1e-4]
  double max_thrust_n = 8.0;           ///< T_max at full pulse [N], [1, 30]
  double thrust_expo = 0.65;           ///< e, [0, 1]
  double start_pulse_us = 1100.0;      ///< dead zone ends here [µs], [1000, 1300]
  double full_pulse_us = 2000.0;       ///< full throttle [µs], [1500, 2100]
  double tau_up_s = 0.06;              ///< spin-up time constant [s], [0.005, 0.5]
  double tau_down_s = 0.09;            ///< spin-down time constant [s], [0.005, 0.5]
};

/// Rotor 2 by default: k_t and T_max 5 % lower, dead zone 15 µs longer (§10).
RotorParams default_rotor2() noexcept;

double max_speed_rad_s(const RotorParams& p) noexcept;
/// Throttle fraction u after the dead zone.
double throttle_fraction(double pulse_us, const RotorParams& p) noexcept;
/// ω_ss for a held pulse.
double steady_speed_rad_s(double pulse_us, const RotorParams& p) noexcept;
/// The same with max_speed_rad_s(p) given: a bench latching pulses computes it once.
double steady_speed_rad_s(double pulse_us, const RotorParams& p, double max_speed) noexcept;
/// ω' for the current speed and the steady speed of the held pulse.
inline double speed_derivative(double speed, double steady_speed, const RotorParams& p) noexcept {
  const double tau = steady_speed > speed ? p.tau_up_s : p.tau_down_s;
  return (steady_speed - speed) / tau;
}
inline double thrust_n(double speed, const RotorParams& p) noexcept {
  return p.thrust_coeff_n_s2 * speed * speed;
}
/// Static thrust for a held pulse (the steady state of the chain).
double static_thrust_n(double pulse_us, const RotorParams& p) noexcept;

void validate(const RotorParams& p, Issues& issues, const std::string& prefix);

}  // namespace sim

#endif  // SIM_ROTOR_HPP
