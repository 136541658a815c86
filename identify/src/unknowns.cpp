#include "identify/unknowns.hpp"

#include <algorithm>
#include <cmath>

#include "sim/plant.hpp"
#include "sim/rotor.hpp"

namespace identify {

namespace {

using Apply = std::function<void(ModelBench&, double)>;

Unknown make(std::string key, std::string unit, double lower, double upper, bool log, double start,
             std::string source, Apply apply) {
  Unknown u;
  u.prior = {std::move(key), lower, upper, log, std::clamp(start, lower, upper), std::move(source)};
  u.unit = std::move(unit);
  u.apply = std::move(apply);
  return u;
}

Unknown fixed(Unknown u, std::string why) {
  u.free = false;
  u.fixed_because = std::move(why);
  return u;
}

}  // namespace

std::vector<Unknown> unknowns(const ModelBench& s, double trim_pulse_us) {
  const sim::PlantParams& p = s.config.plant;
  const sim::RotorParams& r1 = s.config.rotor[0];
  const sim::RotorParams& r2 = s.config.rotor[1];
  const double frame_s = 1.0 / s.config.esc.frame_rate_hz;
  std::vector<Unknown> u;
  u.push_back(make("plant.inertia_kg_m2", "kg·m²", 0.002, 0.1, true, p.inertia_kg_m2,
                   "bars of 0.2–1 m carrying 0.05–0.5 kg at the ends (m·L² from 0.002 to 0.1)",
                   [](ModelBench& b, double v) { b.config.plant.inertia_kg_m2 = v; }));
  u.push_back(make("plant.restoring_n_m_per_rad", "N·m/rad", 0.002, 0.5, true,
                   p.restoring_n_m_per_rad,
                   "pendulum stiffness M·g·d for 0.05–1 kg hanging 1–50 mm below the pivot",
                   [](ModelBench& b, double v) { b.config.plant.restoring_n_m_per_rad = v; }));
  // The scale keeps both terms inside the simulator's ranges (b_bear ≤ 0.2, heave scale ≤ 3).
  double most = 10.0;
  if (p.bearing_damping_n_m_s_per_rad > 0.0)
    most = std::min(most, 0.2 / p.bearing_damping_n_m_s_per_rad);
  if (p.aero_damping_scale > 0.0) most = std::min(most, 3.0 / p.aero_damping_scale);
  u.push_back(make("damping.viscous_scale", "×", 0.1, most, true, 1.0,
                   "×0.1–×10 the start bench's bearing and heave damping (their ratio kept; "
                   "within the simulator's ranges)",
                   [s](ModelBench& b, double v) {
                     b.config.plant.bearing_damping_n_m_s_per_rad =
                         v * s.config.plant.bearing_damping_n_m_s_per_rad;
                     b.config.plant.aero_damping_scale = v * s.config.plant.aero_damping_scale;
                   }));
  u.push_back(make("plant.coulomb_torque_n_m", "N·m", 0.0, 0.01, false, p.coulomb_torque_n_m,
                   "bearing friction of hobby pivots, up to 0.01 N·m",
                   [](ModelBench& b, double v) { b.config.plant.coulomb_torque_n_m = v; }));
  u.push_back(fixed(make("rotor1.max_thrust_n", "N", 0.7 * r1.max_thrust_n, 1.4 * r1.max_thrust_n,
                         false, r1.max_thrust_n, "±40 % of the start bench's thrust curve",
                         [](ModelBench& b, double v) { b.config.rotor[0].max_thrust_n = v; }),
                    "sets the thrust scale: the thrust-stand value of the start bench"));
  u.push_back(fixed(make("rotor1.start_pulse_us", "µs", std::max(1000.0, r1.start_pulse_us - 80.0),
                         std::min(1300.0, r1.start_pulse_us + 80.0), false, r1.start_pulse_us,
                         "±80 µs of the start bench's dead zone",
                         [](ModelBench& b, double v) { b.config.rotor[0].start_pulse_us = v; }),
                    "sets the thrust scale: the thrust-stand value of the start bench"));
  u.push_back(fixed(make("rotor2.start_pulse_us", "µs", std::max(1000.0, r2.start_pulse_us - 80.0),
                         std::min(1300.0, r2.start_pulse_us + 80.0), false, r2.start_pulse_us,
                         "±80 µs of the start bench's dead zone (ESC spread)",
                         [](ModelBench& b, double v) { b.config.rotor[1].start_pulse_us = v; }),
                    "trades against the inertia (see the top of unknowns.hpp): the single-motor "
                    "test's value in the start bench"));
  // After both rotors' curves: rotor 2's gain is what gives it this thrust at the trim.
  u.push_back(make(
      "rotor2.trim_mismatch", "", -0.3, 0.3, false, thrust_mismatch_at(s.config, trim_pulse_us),
      "rotor 2 within ±30 % of rotor 1's thrust at the trim (motor, propeller and "
      "ESC spread)",
      [trim_pulse_us](ModelBench& b, double v) {
        sim::RotorParams& rotor = b.config.rotor[1];
        const double f1 = sim::static_thrust_n(trim_pulse_us, b.config.rotor[0]);
        const double per_newton = sim::static_thrust_n(trim_pulse_us, rotor) / rotor.max_thrust_n;
        if (per_newton > 0.0)
          rotor.max_thrust_n = std::clamp((1.0 + v) * f1 / per_newton, 1.0, 30.0);
      }));
  for (int i = 0; i < 2; ++i) {
    Unknown delay = make("esc" + std::to_string(i + 1) + ".transport_delay_s", "s", 0.0,
                         frame_s - s.config.loop.plant_step_s, false, s.transport_delay_s[i],
                         "from the pulse write to the ESC's latch: within one ESC frame",
                         [i](ModelBench& b, double v) { b.transport_delay_s[i] = v; });
    delay.prior.resolution = s.config.loop.plant_step_s;  // the latch happens on plant steps
    u.push_back(delay);
  }
  // A delay before the rotors' lag and the lag itself add up at the flight's frequencies: the
  // fit searches their sum, so that the scan moves the delays (on their grid) along the valley
  // of equal response; the lag is what is left. After the delays.
  const double mean_delay = 0.5 * (s.transport_delay_s[0] + s.transport_delay_s[1]);
  u.push_back(make("rotor.lag_plus_delay_s", "s", 0.01, 0.3, true,
                   0.5 * (r1.tau_up_s + r2.tau_up_s) + mean_delay,
                   "spin-up lags of 10–300 ms (small to large hobby motors) plus the ESCs' mean "
                   "delay; both rotors' lags, each keeping its spin-down/spin-up ratio",
                   [s](ModelBench& b, double v) {
                     const double lag = std::clamp(
                         v - 0.5 * (b.transport_delay_s[0] + b.transport_delay_s[1]), 0.005, 0.5);
                     for (int i = 0; i < 2; ++i) {
                       const sim::RotorParams& r = s.config.rotor[i];
                       b.config.rotor[i].tau_up_s = lag;
                       b.config.rotor[i].tau_down_s = lag * r.tau_down_s / r.tau_up_s;
                     }
                   }));
  u.push_back(make("imu.gyro_bias_dps", "°/s", -3.0, 3.0, false, s.config.imu.gyro_bias_dps,
                   "what a gyro calibration at rest leaves, well inside ±3 °/s",
                   [](ModelBench& b, double v) { b.config.imu.gyro_bias_dps = v; }));
  u.push_back(
      fixed(make("imu.accel_offset_deg", "°", -5.0, 5.0, false, s.config.imu.accel_offset_deg,
                 "mounting offsets of a hand-fitted IMU, within ±5°",
                 [](ModelBench& b, double v) { b.config.imu.accel_offset_deg = v; }),
            "a constant in the estimate, like rotor 2's thrust offset: the level "
            "calibration's value in the start bench"));
  // The flight's state at the first row: the log begins in flight, where the closed loop keeps
  // the rotors off their pulses' steady speeds, and a lightly damped bar replays a wrong start
  // for seconds.
  const FlightStart& f = s.start;
  u.push_back(make("start.theta_deg", "°", f.theta_deg - 5.0, f.theta_deg + 5.0, false, f.theta_deg,
                   "within 5° of the first logged estimate (its vibration noise and filter lag)",
                   [](ModelBench& b, double v) { b.start.theta_deg = v; }));
  u.push_back(make("start.rate_deg_s", "°/s", f.rate_deg_s - 30.0, f.rate_deg_s + 30.0, false,
                   f.rate_deg_s, "within 30 °/s of the first logged gyro rate (its filter delay)",
                   [](ModelBench& b, double v) { b.start.rate_deg_s = v; }));
  for (int i = 0; i < 2; ++i) {
    const sim::CommandMapping& m = s.config.mapping;
    u.push_back(
        make("start.rotor" + std::to_string(i + 1) + "_pulse_us", "µs",
             std::min(std::max(m.min_us, m.base_us[i] - m.authority_us), f.held_pulse_us[i]),
             std::max(std::min(m.max_us, m.base_us[i] + m.authority_us), f.held_pulse_us[i]), false,
             f.held_pulse_us[i],
             "the rotor at the steady speed of a pulse the firmware can write (its "
             "base ± authority)",
             [i](ModelBench& b, double v) { b.start.held_pulse_us[i] = v; }));
  }
  return u;
}

bool is_flight_start(const Unknown& u) { return u.prior.name.rfind("start.", 0) == 0; }

ModelBench apply(const std::vector<Unknown>& unknowns, const ModelBench& start,
                 const std::vector<double>& values) {
  ModelBench b = start;
  for (std::size_t i = 0; i < unknowns.size(); ++i) unknowns[i].apply(b, values[i]);
  return b;
}

double viscous_damping_at(const sim::SimConfig& c, const double pulse_us[2]) {
  const sim::RotorAero aero{{c.rotor[0].thrust_coeff_n_s2, c.rotor[1].thrust_coeff_n_s2}};
  const sim::BarConstants k = sim::bar_constants(c.plant, aero);
  sim::BarInput in;
  for (int i = 0; i < 2; ++i) in.speed_rad_s[i] = sim::steady_speed_rad_s(pulse_us[i], c.rotor[i]);
  return sim::rate_damping(in, c.plant, k);
}

double thrust_mismatch_at(const sim::SimConfig& c, double pulse_us) {
  return sim::static_thrust_n(pulse_us, c.rotor[1]) / sim::static_thrust_n(pulse_us, c.rotor[0]) -
         1.0;
}

}  // namespace identify
