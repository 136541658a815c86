#include "world.hpp"

#include <cmath>

#include "sim/disturbance.hpp"
#include "sim/rk4.hpp"
#include "sim/rng.hpp"
#include "sim/units.hpp"

namespace fw::sil {

TrialDraws trial_draws(const ::sim::SimConfig& c) {
  TrialDraws d;
  ::sim::Rng rng(c.seed);
  for (double& phase : d.esc_phase) phase = c.esc.random_frame_phase ? rng.uniform() : 0.0;
  d.imu_seed = static_cast<std::uint64_t>(rng.uniform() * 0x1.0p53);
  return d;
}

World::World(const ::sim::SimConfig& c, const WorldStart& start)
    : c_(c),
      plant_(c.plant),
      imu_delay_s_(::sim::dlpf_setting(c.imu.dlpf_cfg).delay_s),
      h_(c.loop.plant_step_s),
      substeps_(static_cast<int>(std::lround(c.loop.control_period_s / c.loop.plant_step_s))),
      delay_steps_(static_cast<int>(std::lround(c.loop.compute_delay_s / c.loop.plant_step_s))),
      step_(std::llround(start.time_s / c.loop.plant_step_s)) {
  model_ = ::sim::RigModel{&plant_, {&c_.rotor[0], &c_.rotor[1]}, {}};
  const ::sim::RotorAero aero{{c_.rotor[0].thrust_coeff_n_s2, c_.rotor[1].thrust_coeff_n_s2}};
  model_.bar = ::sim::bar_constants(plant_, aero);
  const TrialDraws draws = trial_draws(c);
  // sim::run_trial starts its frame grid at the start of the settle phase.
  frame_anchor_s_ = -static_cast<double>(std::lround(c.loop.settle_s / c.loop.control_period_s)) *
                    c.loop.control_period_s;
  x_.theta_rad = start.theta_rad;
  for (int i = 0; i < 2; ++i) {
    esc_[i] = EscLatch{0.0, start.rotor_pulse_us, start.rotor_pulse_us, draws.esc_phase[i], 0};
    hold_.steady_speed_rad_s[i] = ::sim::steady_speed_rad_s(start.rotor_pulse_us, c_.rotor[i]);
    x_.speed_rad_s[i] = hold_.steady_speed_rad_s[i];
  }
  history_.assign(static_cast<std::size_t>(std::ceil(imu_delay_s_ / h_)) + 3, truth_of(x_));
  restart_imu_noise(start.imu_seed);
  clock_.set_us(static_cast<std::uint32_t>(1000000 + step_ * std::llround(h_ * 1e6)));
}

void World::restart_imu_noise(std::uint64_t seed) {
  imu_ = std::make_unique<::sim::Imu>(c_.imu, c_.loop.control_period_s, seed);
}

TruthSample World::truth_of(const ::sim::RigState& s) const noexcept {
  double accel = 0.0;
  if (c_.imu.lever_arm_m != 0.0) accel = model_.derivatives(s, hold_).rate_rad_s;
  return {s.theta_rad, s.rate_rad_s, accel, 0.5 * (s.speed_rad_s[0] + s.speed_rad_s[1])};
}

TruthSample World::delayed_truth() const noexcept {
  const double back = imu_delay_s_ / h_;
  const auto whole = static_cast<std::size_t>(back);
  const double frac = back - static_cast<double>(whole);
  const std::size_t n = history_.size();
  const TruthSample& a = history_[(head_ + n - (whole % n)) % n];
  const TruthSample& b = history_[(head_ + n - ((whole + 1) % n)) % n];
  auto lerp = [frac](double p, double q) { return p + frac * (q - p); };
  return {lerp(a.theta, b.theta), lerp(a.rate, b.rate), lerp(a.accel, b.accel),
          lerp(a.mean_speed, b.mean_speed)};
}

void World::sample_sensor() {
  const TruthSample seen = delayed_truth();
  last_imu_ = imu_->sample({seen.theta, seen.rate, seen.accel, seen.mean_speed});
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

void World::latch(int i, double t_s) noexcept {
  EscLatch& e = esc_[i];
  const std::uint32_t hz = pwm_[i].frame_hz();
  if (hz == 0) return;  // not configured yet: the ESC sees no frames
  const double period = 1.0 / static_cast<double>(hz);
  if (e.frame_hz != hz) {  // (re)build the schedule: frames at anchor + (phase + n)·period
    e.frame_hz = hz;
    e.next_frame_s =
        frame_anchor_s_ +
        (e.phase + std::ceil((t_s - frame_anchor_s_ - 1e-12) / period - e.phase)) * period;
  }
  if (t_s + 1e-12 >= e.next_frame_s) {
    e.latched_us = e.requested_us;
    hold_.steady_speed_rad_s[i] = ::sim::steady_speed_rad_s(e.requested_us, c_.rotor[i]);
    while (e.next_frame_s <= t_s + 1e-12) e.next_frame_s += period;
  }
}

void World::advance_period() {
  const double t0 = time_s();
  const ::sim::PayloadStep* payload = ::sim::active_payload(c_.disturbance, t0);
  if (payload != payload_) {  // as in sim::run_trial: the payload changes from this period on
    payload_ = payload;
    plant_.payload_mass_kg = payload != nullptr ? payload->mass_kg : c_.plant.payload_mass_kg;
    plant_.payload_position_m =
        payload != nullptr ? payload->position_m : c_.plant.payload_position_m;
    const ::sim::RotorAero aero{{c_.rotor[0].thrust_coeff_n_s2, c_.rotor[1].thrust_coeff_n_s2}};
    model_.bar = ::sim::bar_constants(plant_, aero);
  }
  const auto step_us = static_cast<std::uint32_t>(std::llround(h_ * 1e6));
  for (int j = 0; j < substeps_; ++j) {
    const double tj = time_s();
    for (int i = 0; i < 2; ++i) {
      if (j == delay_steps_) esc_[i].requested_us = pwm_[i].pending_us();
      latch(i, tj);
    }
    hold_.disturbance_torque_n_m = ::sim::disturbance_torque_n_m(c_.disturbance, tj);
    x_ = ::sim::rk4_step(x_, h_,
                         [&](const ::sim::RigState& s) { return model_.derivatives(s, hold_); });
    head_ = (head_ + 1) % history_.size();
    history_[head_] = truth_of(x_);
    ++step_;
    clock_.advance_us(step_us);
  }
}

}  // namespace fw::sil
