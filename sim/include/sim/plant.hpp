// sim/plant.hpp — the bar on its pivot: parameters, state, input and a pure derivatives().
//
// Sign convention: theta > 0 when rotor 1's end is up; rotor 1's thrust makes positive torque.
//   nonlinear (default, docs/plant.md §2.1):
//     J·θ'' = L·(F1 − F2) − b_bear·θ' − b_aero(F1, F2)·θ' − k·sin θ − τ_c·sat(θ'/ε)
//             − m_p·g·x_p·cos θ + τ_stop(θ, θ') + τ_dist
//   linear (the paper's Eq. 1):  J·θ'' = L·(F1 − F2) − b_bear·θ' − k·θ + τ_dist
// b_aero is the propellers' heave damping (§2.2): each rotor contributes
// L²·h·∂T/∂V-factor·F_i/v_h(F_i), and with F = k_t·ω² that is L²·h·√(2ρA·k_t)·|ω_i| (no sqrt).
// Coulomb friction is smoothed with a C¹ cubic saturation of width ε so RK4 stays accurate
// (a true stick/slip switch would need event location). Hard stops are a stiff spring-damper
// acting beyond ±θ_stop. The payload (a mass m_p at signed position x_p along the bar, + towards
// rotor 1) adds m_p·x_p² to J and its weight torque; it is how the payload-step disturbance acts.
#ifndef SIM_PLANT_HPP
#define SIM_PLANT_HPP

#include <cmath>
#include <string>

#include "sim/issue.hpp"

namespace sim {

enum class PlantModel { Nonlinear, Linear };

struct PlantParams {
  PlantModel model = PlantModel::Nonlinear;
  double inertia_kg_m2 = 0.015;                  ///< J, [0.001, 0.2]
  double arm_m = 0.25;                           ///< L, pivot to rotor axis, [0.05, 1]
  double restoring_n_m_per_rad = 0.06;           ///< k = M·g·d, [-1, 2] (negative: inverted)
  double bearing_damping_n_m_s_per_rad = 0.006;  ///< b_bear, [0, 0.2]
  bool aero_damping = true;                      ///< propeller heave damping on/off
  double aero_damping_scale = 1.0;               ///< multiplies b_aero, [0, 3]
  double heave_factor = 0.279;                   ///< aσ/(16λ_h + aσ) for an APC 10×4.7, [0, 1]
  double prop_diameter_m = 0.254;                ///< D, [0.05, 0.6]
  double air_density_kg_m3 = 1.225;              ///< ρ, [0.5, 1.5]
  double coulomb_torque_n_m = 0.0005;            ///< τ_c, [0, 0.05]
  double coulomb_smoothing_rad_s = 0.005;        ///< ε, [1e-4, 0.1]
  double stop_angle_rad = 0.7853981633974483;    ///< ±45°, [5°, 90°]
  double stop_stiffness_n_m_per_rad = 500.0;     ///< [1, 2000]
  double stop_damping_n_m_s_per_rad = 3.0;       ///< [0, 20]
  double payload_mass_kg = 0.0;                  ///< m_p, [0, 1]
  double payload_position_m = 0.0;               ///< x_p, [-1, 1]
};

/// thrust coefficient k_t of each rotor, needed for the aero damping's |ω| form.
struct RotorAero {
  double thrust_coeff_n_s2[2] = {1.53e-5, 1.53e-5};
};

struct BarState {
  double theta_rad = 0.0;
  double rate_rad_s = 0.0;
};

inline BarState operator+(const BarState& a, const BarState& b) noexcept {
  return {a.theta_rad + b.theta_rad, a.rate_rad_s + b.rate_rad_s};
}
inline BarState operator*(const BarState& a, double s) noexcept {
  return {a.theta_rad * s, a.rate_rad_s * s};
}

struct BarInput {
  double thrust_n[2] = {0.0, 0.0};
  double speed_rad_s[2] = {0.0, 0.0};  ///< rotor speeds (for the heave damping)
  double disturbance_torque_n_m = 0.0;
};

/// Precomputed constants of the bar (derived once from the parameters, not per step).
struct BarConstants {
  double inv_inertia = 0.0;            ///< 1 / (J + m_p x_p²)
  double aero_per_speed[2] = {};       ///< b_aero contribution per rad/s of rotor speed
  double payload_torque = 0.0;         ///< m_p g x_p
  double inv_coulomb_smoothing = 0.0;  ///< 1 / ε
};

BarConstants bar_constants(const PlantParams& p, const RotorAero& aero);

void validate(const PlantParams& p, Issues& issues, const std::string& prefix = "plant");

const char* to_string(PlantModel m) noexcept;

// The inner loop (the plant step evaluates bar_torque() four times) is defined here,
// inline, so that the loop can keep the whole step in registers.

namespace plant_detail {

// C¹ saturation: s·(1.5 − 0.5 s²) inside |s| < 1, sign(s) outside. Cheaper than tanh and exact
// Coulomb friction once |θ'| > ε. Clamping first gives exactly the same values (the cubic is
// ±1 at ±1) without a branch: near rest θ' dithers around ±ε, where a branch mispredicts.
inline double smooth_sign(double s) noexcept {
  const double q = s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
  return q * (1.5 - 0.5 * q * q);
}

}  // namespace plant_detail

/// The sine the nonlinear model uses: the Taylor series to x¹⁵ (Horner form) is within 1e-11 of
/// std::sin for |x| ≤ 1.6 rad (stops at ±45° plus penetration) and about 4× cheaper; sin θ is
/// the costliest term of the RK4 inner loop. Outside that range std::sin is used.
inline double bar_sine(double x) noexcept {
  if (!(std::fabs(x) <= 1.6)) return std::sin(x);
  const double x2 = x * x;
  double p = -1.0 / 1307674368000.0;  // −1/15!
  p = p * x2 + 1.0 / 6227020800.0;    // 1/13!
  p = p * x2 - 1.0 / 39916800.0;      // −1/11!
  p = p * x2 + 1.0 / 362880.0;        // 1/9!
  p = p * x2 - 1.0 / 5040.0;          // −1/7!
  p = p * x2 + 1.0 / 120.0;           // 1/5!
  p = p * x2 - 1.0 / 6.0;             // −1/3!
  p = p * x2 + 1.0;
  return x * p;
}

/// The cosine to match: the Taylor series to x¹⁶ is within 1e-12 of std::cos for |x| ≤ 1.6 rad.
inline double bar_cosine(double x) noexcept {
  if (!(std::fabs(x) <= 1.6)) return std::cos(x);
  const double x2 = x * x;
  double p = 1.0 / 20922789888000.0;  // 1/16!
  p = p * x2 - 1.0 / 87178291200.0;   // −1/14!
  p = p * x2 + 1.0 / 479001600.0;     // 1/12!
  p = p * x2 - 1.0 / 3628800.0;       // −1/10!
  p = p * x2 + 1.0 / 40320.0;         // 1/8!
  p = p * x2 - 1.0 / 720.0;           // −1/6!
  p = p * x2 + 1.0 / 24.0;            // 1/4!
  p = p * x2 - 0.5;                   // −1/2!
  return p * x2 + 1.0;
}

struct SineCosine {
  double sin = 0.0;
  double cos = 1.0;
};

inline SineCosine bar_sine_cosine(double x) noexcept { return {bar_sine(x), bar_cosine(x)}; }

/// sin and cos of θ + δ from those of θ by angle addition, for the small δ of one plant step:
/// with |δ| ≤ 0.02 rad the series of sin δ (to δ⁷) and cos δ (to δ⁸) are exact to rounding,
/// and the result needs four multiplications instead of two series in θ + δ. A larger δ (a bar
/// turning faster than 20 rad/s at a 1 ms step) takes the series in θ + δ itself.
inline SineCosine rotated(const SineCosine& a, double theta, double delta) noexcept {
  if (!(std::fabs(delta) <= 0.02)) return bar_sine_cosine(theta + delta);
  const double d2 = delta * delta;
  const double sin_d = delta * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
  const double one_minus_cos_d = d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0)));
  return {a.sin + (a.cos * sin_d - a.sin * one_minus_cos_d),
          a.cos - (a.sin * sin_d + a.cos * one_minus_cos_d)};
}

/// Heave damping b_aero for the given rotor speeds [N·m·s/rad] (0 when switched off or linear).
inline double aero_damping(const BarInput& u, const PlantParams& p,
                           const BarConstants& c) noexcept {
  if (p.model == PlantModel::Linear || !p.aero_damping) return 0.0;
  return c.aero_per_speed[0] * std::fabs(u.speed_rad_s[0]) +
         c.aero_per_speed[1] * std::fabs(u.speed_rad_s[1]);
}

/// The net torque on the bar [N·m] (θ'' = torque / J): `drive_torque` is the thrust torque
/// plus the disturbance, `damping` the bearing plus heave damping at these rotor speeds, and
/// sin θ, cos θ are given (the plant step gets them by angle addition). The terms in θ' come
/// last: θ' is what the plant step's next stage waits for.
inline double bar_torque(double theta, const SineCosine& sc, double rate, double drive_torque,
                         double damping, const PlantParams& p, const BarConstants& c) noexcept {
  if (p.model == PlantModel::Linear) {
    return (drive_torque - p.restoring_n_m_per_rad * theta) - damping * rate;
  }
  double torque = drive_torque - p.restoring_n_m_per_rad * sc.sin;
  if (c.payload_torque != 0.0) torque -= c.payload_torque * sc.cos;
  const double beyond = std::fabs(theta) - p.stop_angle_rad;
  double rate_damping = damping;
  if (beyond > 0.0) {
    torque -= (theta > 0.0 ? 1.0 : -1.0) * p.stop_stiffness_n_m_per_rad * beyond;
    rate_damping += p.stop_damping_n_m_s_per_rad;
  }
  const double friction =
      p.coulomb_torque_n_m * plant_detail::smooth_sign(rate * c.inv_coulomb_smoothing);
  return torque - (rate_damping * rate + friction);
}

/// The drive torque L·(F1 − F2) + τ_dist and the damping b_bear + b_aero of an input.
inline double drive_torque(const BarInput& u, const PlantParams& p) noexcept {
  return p.arm_m * (u.thrust_n[0] - u.thrust_n[1]) + u.disturbance_torque_n_m;
}
inline double rate_damping(const BarInput& u, const PlantParams& p,
                           const BarConstants& c) noexcept {
  return p.bearing_damping_n_m_s_per_rad + aero_damping(u, p, c);
}

/// dx/dt of the bar: (θ', θ'').
inline BarState derivatives(const BarState& x, const BarInput& u, const PlantParams& p,
                            const BarConstants& c) noexcept {
  const SineCosine sc{p.model == PlantModel::Linear ? 0.0 : bar_sine(x.theta_rad),
                      c.payload_torque != 0.0 ? bar_cosine(x.theta_rad) : 1.0};
  return {x.rate_rad_s, bar_torque(x.theta_rad, sc, x.rate_rad_s, drive_torque(u, p),
                                   rate_damping(u, p, c), p, c) *
                            c.inv_inertia};
}

}  // namespace sim

#endif  // SIM_PLANT_HPP
