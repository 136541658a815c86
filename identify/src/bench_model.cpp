#include "identify/bench_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/bench_stepper.hpp"
#include "sim/estimator.hpp"
#include "sim/units.hpp"

namespace identify {

sim::SimConfig model_config(const ModelBench& bench, double period_s) {
  sim::SimConfig c = bench.config;
  c.loop.control_period_s = period_s;
  c.loop.compute_delay_s = 0.0;
  c.esc.random_frame_phase = false;
  c.imu.gyro_noise_density_dps_rthz = 0.0;
  c.imu.accel_noise_density_ug_rthz = 0.0;
  c.imu.gyro_bias_walk_dps_rts = 0.0;
  c.imu.vibration_g_rms = 0.0;
  c.disturbance = {};
  c.trajectory.moves.clear();
  const sim::Issues issues = sim::validate(c);
  if (!issues.empty())
    throw std::invalid_argument("the bench cannot be simulated: " + issues.front().key + ": " +
                                issues.front().message);
  return c;
}

FlightStart flight_start_of(const FlightLog& log, double gyro_bias_dps) {
  FlightStart s;
  if (log.size() == 0) return s;
  s.theta_deg = log.theta_deg[0];
  s.rate_deg_s = log.rate_deg_s[0] - gyro_bias_dps;
  for (std::size_t i = 0; i < 2; ++i) s.held_pulse_us[i] = log.pulse_us[i][0];
  return s;
}

Prediction simulate(const sim::SimConfig& c, const ModelBench& model, const FlightLog& log,
                    std::size_t count) {
  count = std::min(count, log.size());
  Prediction p;
  p.theta_deg.reserve(count);
  p.rate_deg_s.reserve(count);
  p.true_theta_deg.reserve(count);
  if (count == 0) return p;
  const double frame_s = 1.0 / c.esc.frame_rate_hz;
  sim::BenchStart start;
  start.theta_rad = sim::deg_to_rad(model.start.theta_deg - c.imu.accel_offset_deg);
  start.rate_rad_s = sim::deg_to_rad(model.start.rate_deg_s);
  for (int i = 0; i < 2; ++i) {
    start.esc_phase[i] = std::clamp(model.transport_delay_s[i] / frame_s, 0.0, 1.0 - 1e-9);
    start.pulse_us[i] = model.start.held_pulse_us[i];
  }
  sim::BenchStepper bench(c, start);
  for (int i = 0; i < 2; ++i) bench.set_frame_rate_hz(i, c.esc.frame_rate_hz);
  sim::Estimator estimator(c.estimator, c.loop.control_period_s);
  for (std::size_t k = 0; k < count; ++k) {
    const sim::ImuSample s = bench.sample_imu();
    p.theta_deg.push_back(sim::rad_to_deg(estimator.update(s)));
    p.rate_deg_s.push_back(sim::rad_to_deg(s.gyro_rad_s));
    p.true_theta_deg.push_back(sim::rad_to_deg(bench.state().theta_rad));
    const double pulses[2] = {log.pulse_us[0][k], log.pulse_us[1][k]};
    bench.advance_period(pulses);
  }
  return p;
}

}  // namespace identify
