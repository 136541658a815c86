// sim/rig.hpp — the integrated state of bar and rotors, its derivative and one plant step for
// held pulses.
//
// The plant step solves each rotor's lag exactly: with the pulse held, ω_ss is constant and
// ω(t) = ω_ss + (ω0 − ω_ss)·e^(−t/τ), where τ (τ_up or τ_down) is fixed for the whole step
// because ω approaches ω_ss without crossing it. The bar is integrated by classical RK4 over
// those exact rotor speeds (at the step's start, middle and end); the stages' sin θ and cos θ
// come from the start's by angle addition. Against RK4 of the whole state (derivatives()) this
// removes the rotors from the integrator and three of the four sine series from its chain.
#ifndef SIM_RIG_HPP
#define SIM_RIG_HPP

#include <cmath>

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

/// What a plant step of `step_s` precomputes: each rotor's lag decay e^(−c·h/τ) over half and
/// the whole step, spinning up (τ_up) and down (τ_down).
struct RigStep {
  double step_s = 0.0;
  double decay_half[2][2] = {};  ///< [rotor][0: up, 1: down]
  double decay_full[2][2] = {};
};

inline RigStep rig_step(const RotorParams* const rotor[2], double step_s) noexcept {
  RigStep k;
  k.step_s = step_s;
  for (int i = 0; i < 2; ++i) {
    const double tau[2] = {rotor[i]->tau_up_s, rotor[i]->tau_down_s};
    for (int side = 0; side < 2; ++side) {
      k.decay_half[i][side] = std::exp(-0.5 * step_s / tau[side]);
      k.decay_full[i][side] = std::exp(-step_s / tau[side]);
    }
  }
  return k;
}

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

  /// One plant step with the inputs held (see the top of this file); `sc` holds sin θ and
  /// cos θ of `x` and is carried to those of the result. Flattened (everything it calls is
  /// inlined) so the whole step stays in registers: it is the trial's dominant cost.
  [[gnu::flatten]] RigState step(const RigState& x, const RigHold& hold, const RigStep& k,
                                 SineCosine& sc) const noexcept {
    const double h = k.step_s;
    // The rotors, exactly, at the step's start, middle and end: the bar's inputs at its stages.
    RigState half = x, full = x;
    for (int i = 0; i < 2; ++i) {
      const double steady = hold.steady_speed_rad_s[i];
      const int side = steady > x.speed_rad_s[i] ? 0 : 1;
      const double gap = x.speed_rad_s[i] - steady;
      half.speed_rad_s[i] = steady + gap * k.decay_half[i][side];
      full.speed_rad_s[i] = steady + gap * k.decay_full[i][side];
    }
    const double tau_d = hold.disturbance_torque_n_m;
    const BarInput u0 = bar_input(x, tau_d), uh = bar_input(half, tau_d),
                   uf = bar_input(full, tau_d);
    const PlantParams& p = *plant;
    const double drive0 = drive_torque(u0, p), drive_h = drive_torque(uh, p),
                 drive_f = drive_torque(uf, p);
    const double damp0 = rate_damping(u0, p, bar), damp_h = rate_damping(uh, p, bar),
                 damp_f = rate_damping(uf, p, bar);

    // The bar: classical RK4, θ'' = torque/J with 1/J folded into the stage increments.
    const double th = x.theta_rad, w = x.rate_rad_s;
    const double half_h = 0.5 * h, half_hj = 0.5 * h * bar.inv_inertia, hj = h * bar.inv_inertia;
    const double t1 = bar_torque(th, sc, w, drive0, damp0, p, bar);
    const double w2 = w + half_hj * t1;
    const double t2 =
        bar_torque(th + half_h * w, rotated(sc, th, half_h * w), w2, drive_h, damp_h, p, bar);
    const double w3 = w + half_hj * t2;
    const double t3 =
        bar_torque(th + half_h * w2, rotated(sc, th, half_h * w2), w3, drive_h, damp_h, p, bar);
    const double w4 = w + hj * t3;
    const double t4 = bar_torque(th + h * w3, rotated(sc, th, h * w3), w4, drive_f, damp_f, p, bar);
    const double turn = (h / 6.0) * ((w + w4) + 2.0 * (w2 + w3));
    sc = rotated(sc, th, turn);
    return {th + turn,
            w + (hj / 6.0) * ((t1 + t4) + 2.0 * (t2 + t3)),
            {full.speed_rad_s[0], full.speed_rad_s[1]}};
  }
};

}  // namespace sim

#endif  // SIM_RIG_HPP
