// sim/trace.hpp — every signal of a trial, one entry per control period (struct of arrays).
#ifndef SIM_TRACE_HPP
#define SIM_TRACE_HPP

#include <cstddef>
#include <vector>

namespace sim {

struct Trace {
  std::vector<double> t_s;
  std::vector<double> reference_deg;
  std::vector<double> theta_deg;        ///< true bar angle
  std::vector<double> theta_est_deg;    ///< what the controller saw
  std::vector<double> rate_deg_s;       ///< true rate
  std::vector<double> gyro_dps;         ///< gyro reading used by the estimator
  std::vector<double> accel_angle_deg;  ///< accelerometer angle used by the estimator
  std::vector<double> duty_pct[2];      ///< command applied (controller or forced)
  std::vector<double> pulse_us[2];      ///< quantised pulse requested from each ESC
  std::vector<double> speed_rad_s[2];   ///< rotor speeds at the sample
  std::vector<double> thrust_n[2];
  std::vector<double> disturbance_torque_n_m;
  /// The paper's Lyapunov function (§2.2) on the true state: V = ½Jθ'² + ½kθ² [J] and
  /// V' = −bθ'² + uθ' [W], u = L(F1 − F2), b = bearing + aero damping at the current rotor speeds.
  std::vector<double> energy_j;
  std::vector<double> energy_rate_w;
  std::vector<double> ctrl_error_rate_deg_s;      ///< the controller's ė (its status)
  std::vector<double> ctrl_error_integral_deg_s;  ///< the controller's ∫e (its status)
  std::vector<int> ctrl_saturated;                ///< 1 when an output hit 0 % or 100 %
  std::vector<int> forced;   ///< 1 while the forced-rotor disturbance overrides the controller
  std::vector<int> dropout;  ///< 1 while the IMU read fails

  std::size_t size() const noexcept { return t_s.size(); }
  void reserve(std::size_t n);
  void clear() noexcept;  ///< empties every column and keeps its capacity
};

/// Calls f on every column of `t` (a Trace or a const Trace): the real-valued ones in
/// declaration order, then the flags; f must take both std::vector<double> and std::vector<int>.
template <typename T, typename F>
void for_each_column(T& t, F&& f) {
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

}  // namespace sim

#endif  // SIM_TRACE_HPP
