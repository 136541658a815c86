#include "sim/trace.hpp"

namespace sim {

namespace {

// Applies f (a generic lambda) to every column.
template <typename F>
void for_each_column(Trace& t, F&& f) {
  for (auto* v : {&t.t_s,
                  &t.reference_deg,
                  &t.theta_deg,
                  &t.theta_est_deg,
                  &t.rate_deg_s,
                  &t.gyro_dps,
                  &t.accel_angle_deg,
                  &t.duty_pct[0],
                  &t.duty_pct[1],
                  &t.pulse_us[0],
                  &t.pulse_us[1],
                  &t.speed_rad_s[0],
                  &t.speed_rad_s[1],
                  &t.thrust_n[0],
                  &t.thrust_n[1],
                  &t.disturbance_torque_n_m,
                  &t.energy_j,
                  &t.energy_rate_w,
                  &t.ctrl_error_rate_deg_s,
                  &t.ctrl_error_integral_deg_s})
    f(*v);
  for (auto* v : {&t.ctrl_saturated, &t.forced, &t.dropout}) f(*v);
}

}  // namespace

void Trace::reserve(std::size_t n) {
  for_each_column(*this, [n](auto& v) { v.reserve(n); });
}

void Trace::clear() noexcept {
  for_each_column(*this, [](auto& v) { v.clear(); });
}

}  // namespace sim
