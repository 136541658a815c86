#include "sim/plant.hpp"

#include <cmath>

#include "sim/units.hpp"

namespace sim {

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
  c.inv_coulomb_smoothing = 1.0 / p.coulomb_smoothing_rad_s;
  return c;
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
