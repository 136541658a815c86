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
  double inv_inertia = 0.0;       ///< 1 / (J + m_p x_p²)
  double aero_per_speed[2] = {};  ///< b_aero contribution per rad/s of rotor speed
  double payload_torque = 0.0;    ///< m_p g x_p
};

BarConstants bar_constants(const PlantParams& p, const RotorAero& aero);

/// dx/dt of the bar: (θ', θ'').
BarState derivatives(const BarState& x, const BarInput& u, const PlantParams& p,
                     const BarConstants& c) noexcept;

/// Heave damping b_aero for the given rotor speeds [N·m·s/rad] (0 when switched off or linear).
double aero_damping(const BarInput& u, const PlantParams& p, const BarConstants& c) noexcept;

/// The sine the nonlinear model uses (a series within 1e-11 of std::sin on the working range).
double bar_sine(double theta_rad) noexcept;

void validate(const PlantParams& p, Issues& issues, const std::string& prefix = "plant");

const char* to_string(PlantModel m) noexcept;

}  // namespace sim

#endif  // SIM_PLANT_HPP
