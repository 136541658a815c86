#include "world.hpp"

#include <cmath>

#include "sim/units.hpp"

namespace fw::sil {

namespace {

::sim::BenchStart bench_start(const ::sim::SimConfig& c, const WorldStart& start) {
  const double ts = c.loop.control_period_s;
  const ::sim::TrialDraws draws = ::sim::trial_draws(c);
  ::sim::BenchStart b;
  b.period = std::llround(start.time_s / ts);
  // sim::run_trial starts its frame grid at the start of the settle phase.
  b.frame_anchor_s = -static_cast<double>(std::lround(c.loop.settle_s / ts)) * ts;
  b.theta_rad = start.theta_rad;
  for (int i = 0; i < 2; ++i) {
    b.esc_phase[i] = draws.esc_phase[i];
    b.pulse_us[i] = start.rotor_pulse_us;
  }
  b.rotors_at_speed = true;
  b.imu_seed = start.imu_seed;
  return b;
}

}  // namespace

World::World(const ::sim::SimConfig& c, const WorldStart& start)
    : c_(c),
      bench_(c_, bench_start(c_, start)),
      period_us_(static_cast<std::uint32_t>(std::llround(c.loop.control_period_s * 1e6))) {
  clock_.set_us(static_cast<std::uint32_t>(1000000 + bench_.period() * period_us_));
}

void World::sample_sensor() {
  last_imu_ = bench_.sample_imu();
  // The sensor model gives the in-plane rate and specific forces; the register model turns
  // them into the words of the programmed ranges on the axes the mounting says.
  double gyro_dps[3] = {0.0, 0.0, 0.0};
  double accel_g[3] = {0.0, 0.0, 0.0};
  gyro_dps[mounting_.gyro_axis] =
      static_cast<double>(mounting_.gyro_sign) * ::sim::rad_to_deg(last_imu_.gyro_rad_s);
  accel_g[mounting_.along_axis] =
      static_cast<double>(mounting_.along_sign) * last_imu_.accel_x_m_s2 / ::sim::kGravity_m_s2;
  accel_g[mounting_.up_axis] = last_imu_.accel_z_m_s2 / ::sim::kGravity_m_s2;
  mpu_.set_motion(gyro_dps, accel_g);
}

void World::advance_period() {
  double requested_us[2];
  for (int i = 0; i < 2; ++i) {
    // The ESC sees frames at the rate the firmware configured (none before it does).
    bench_.set_frame_rate_hz(i, static_cast<double>(pwm_[i].frame_hz()));
    requested_us[i] = pwm_[i].pending_us();
  }
  bench_.advance_period(requested_us);
  clock_.advance_us(period_us_);
}

}  // namespace fw::sil
