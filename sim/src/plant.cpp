#include "sim/plant.hpp"

#include <cmath>

#include "sim/units.hpp"

namespace sim {

namespace {

// C¹ saturation: s·(1.5 − 0.5 s²) inside |s| < 1, sign(s) outside. Cheaper than tanh and exact
// Coulomb friction once |θ'| > ε.
double smooth_sign(double s) noexcept {
  if (s >= 1.0) return 1.0;
  if (s <= -1.0) return -1.0;
  return s * (1.5 - 0.5 * s * s);
}

// sin x for the bar's working range: the Taylor series to x¹⁵ (Horner form) is within 1e-11 of
// std::sin for |x| ≤ 1.6 rad (stops at ±45° plus penetration) and about 4× cheaper; sin θ is the
// costliest term of the RK4 inner loop. Outside that range std::sin is used.
double bar_sin(double x) noexcept {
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

}  // namespace

double bar_sine(double theta_rad) noexcept { return bar_sin(theta_rad); }

BarConstants bar_constants(const PlantParams& p, const RotorAero& aero) {
  BarConstants c;
  const double j =
      p.inertia_kg_m2 + p.payload_mass_kg * p.payload_position_m * p.payload_position_m;
  c.inv_inertia = 1.0 / j;
  const double disc_area = kPi * 0.25 * p.prop_diameter_m * p.prop_diameter_m;
  for (int i = 0; i < 2; ++i) {
    // L²·h·F/v_h with v_h = √(F/(2ρA)) equals L²·h·√(2ρA·F) = L²·h·√(2ρA·k_t)·|ω|.
    c.aero_per_speed[i] =
        p.aero_damping_scale * p.arm_m * p.arm_m * p.heave_factor *
        std::sqrt(2.0 * p.air_density_kg_m3 * disc_area * aero.thrust_coeff_n_s2[i]);
  }
  c.payload_torque = p.payload_mass_kg * kGravity_m_s2 * p.payload_position_m;
  return c;
}

double aero_damping(const BarInput& u, const PlantParams& p, const BarConstants& c) noexcept {
  if (p.model == PlantModel::Linear || !p.aero_damping) return 0.0;
  return c.aero_per_speed[0] * std::fabs(u.speed_rad_s[0]) +
         c.aero_per_speed[1] * std::fabs(u.speed_rad_s[1]);
}

BarState derivatives(const BarState& x, const BarInput& u, const PlantParams& p,
                     const BarConstants& c) noexcept {
  const double thrust_torque = p.arm_m * (u.thrust_n[0] - u.thrust_n[1]);
  double torque = thrust_torque + u.disturbance_torque_n_m;
  if (p.model == PlantModel::Linear) {
    torque -=
        p.bearing_damping_n_m_s_per_rad * x.rate_rad_s + p.restoring_n_m_per_rad * x.theta_rad;
    return {x.rate_rad_s, torque * c.inv_inertia};
  }
  const double damping = p.bearing_damping_n_m_s_per_rad + aero_damping(u, p, c);
  torque -= damping * x.rate_rad_s;
  torque -= p.restoring_n_m_per_rad * bar_sin(x.theta_rad);
  if (c.payload_torque != 0.0) torque -= c.payload_torque * std::cos(x.theta_rad);
  torque -= p.coulomb_torque_n_m * smooth_sign(x.rate_rad_s / p.coulomb_smoothing_rad_s);
  const double beyond = std::fabs(x.theta_rad) - p.stop_angle_rad;
  if (beyond > 0.0) {
    const double side = x.theta_rad > 0.0 ? 1.0 : -1.0;
    torque -=
        side * p.stop_stiffness_n_m_per_rad * beyond + p.stop_damping_n_m_s_per_rad * x.rate_rad_s;
  }
  return {x.rate_rad_s, torque * c.inv_inertia};
}

void validate(const PlantParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "inertia_kg_m2", p.inertia_kg_m2, 0.001, 0.2, "kg·m²");
  check_range(issues, k + "arm_m", p.arm_m, 0.05, 1.0, "m");
  check_range(issues, k + "restoring_n_m_per_rad", p.restoring_n_m_per_rad, -1.0, 2.0, "N·m/rad");
  check_range(issues, k + "bearing_damping_n_m_s_per_rad", p.bearing_damping_n_m_s_per_rad, 0.0,
              0.2, "N·m·s/rad");
  check_range(issues, k + "aero_damping_scale", p.aero_damping_scale, 0.0, 3.0, "");
  check_range(issues, k + "heave_factor", p.heave_factor, 0.0, 1.0, "");
  check_range(issues, k + "prop_diameter_m", p.prop_diameter_m, 0.05, 0.6, "m");
  check_range(issues, k + "air_density_kg_m3", p.air_density_kg_m3, 0.5, 1.5, "kg/m³");
  check_range(issues, k + "coulomb_torque_n_m", p.coulomb_torque_n_m, 0.0, 0.05, "N·m");
  check_range(issues, k + "coulomb_smoothing_rad_s", p.coulomb_smoothing_rad_s, 1e-4, 0.1, "rad/s");
  check_range(issues, k + "stop_angle_deg", rad_to_deg(p.stop_angle_rad), 5.0, 90.0, "deg");
  check_range(issues, k + "stop_stiffness_n_m_per_rad", p.stop_stiffness_n_m_per_rad, 1.0, 2000.0,
              "N·m/rad");
  check_range(issues, k + "stop_damping_n_m_s_per_rad", p.stop_damping_n_m_s_per_rad, 0.0, 20.0,
              "N·m·s/rad");
  check_range(issues, k + "payload_mass_kg", p.payload_mass_kg, 0.0, 1.0, "kg");
  check_range(issues, k + "payload_position_m", p.payload_position_m, -1.0, 1.0, "m");
}

const char* to_string(PlantModel m) noexcept {
  return m == PlantModel::Linear ? "linear" : "nonlinear";
}

}  // namespace sim
