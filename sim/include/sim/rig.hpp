// sim/rig.hpp — the integrated state of bar and rotors and its derivative for held pulses.
#ifndef SIM_RIG_HPP
#define SIM_RIG_HPP

#include "sim/plant.hpp"
#include "sim/rk4.hpp"
#include "sim/rotor.hpp"

namespace sim {

struct RigState {
  double theta_rad = 0.0;
  double rate_rad_s = 0.0;
  double speed_rad_s[2] = {0.0, 0.0};
};

inline RigState operator+(const RigState& a, const RigState& b) noexcept {
  return {a.theta_rad + b.theta_rad,
          a.rate_rad_s + b.rate_rad_s,
          {a.speed_rad_s[0] + b.speed_rad_s[0], a.speed_rad_s[1] + b.speed_rad_s[1]}};
}
inline RigState operator*(const RigState& a, double s) noexcept {
  return {a.theta_rad * s, a.rate_rad_s * s, {a.speed_rad_s[0] * s, a.speed_rad_s[1] * s}};
}

/// What is held constant over one plant step.
struct RigHold {
  double steady_speed_rad_s[2] = {0.0, 0.0};  ///< from the pulses the ESCs latched
  double disturbance_torque_n_m = 0.0;
};

struct RigModel {
  const PlantParams* plant;
  const RotorParams* rotor[2];
  BarConstants bar;

  BarInput bar_input(const RigState& x, double disturbance) const noexcept {
    BarInput u;
    for (int i = 0; i < 2; ++i) {
      u.speed_rad_s[i] = x.speed_rad_s[i];
      u.thrust_n[i] = thrust_n(x.speed_rad_s[i], *rotor[i]);
    }
    u.disturbance_torque_n_m = disturbance;
    return u;
  }

  RigState derivatives(const RigState& x, const RigHold& h) const noexcept {
    const BarState d = sim::derivatives({x.theta_rad, x.rate_rad_s},
                                        bar_input(x, h.disturbance_torque_n_m), *plant, bar);
    return {d.theta_rad,
            d.rate_rad_s,
            {speed_derivative(x.speed_rad_s[0], h.steady_speed_rad_s[0], *rotor[0]),
             speed_derivative(x.speed_rad_s[1], h.steady_speed_rad_s[1], *rotor[1])}};
  }

  /// One RK4 step of size `step_s` with the inputs held. Flattened (everything it calls is
  /// inlined) so the four derivative evaluations stay in registers: the plant step is the
  /// trial's dominant cost, and without this it spends half its time passing arguments.
  [[gnu::flatten]] RigState step(const RigState& x, double step_s,
                                 const RigHold& h) const noexcept {
    return rk4_step(x, step_s, [&](const RigState& s) { return derivatives(s, h); });
  }
};

}  // namespace sim

#endif  // SIM_RIG_HPP
