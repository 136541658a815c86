#include "sim/trace.hpp"

namespace sim {

void Trace::reserve(std::size_t n) {
  for (auto* v :
       {&t_s, &reference_deg, &theta_deg, &theta_est_deg, &rate_deg_s, &gyro_dps, &accel_angle_deg,
        &duty_pct[0], &duty_pct[1], &pulse_us[0], &pulse_us[1], &speed_rad_s[0], &speed_rad_s[1],
        &thrust_n[0], &thrust_n[1], &disturbance_torque_n_m}) {
    v->reserve(n);
  }
  for (auto* v : {&energy_j, &energy_rate_w, &ctrl_error_rate_deg_s, &ctrl_error_integral_deg_s})
    v->reserve(n);
  ctrl_saturated.reserve(n);
  forced.reserve(n);
  dropout.reserve(n);
}

}  // namespace sim
