#include "sim/bench_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/disturbance.hpp"
#include "sim/rig_pair.hpp"
#include "sim/rng.hpp"

namespace sim {

TrialDraws trial_draws(const SimConfig& c) {
  TrialDraws d;
  Rng rng(c.seed);
  for (double& phase : d.esc_phase) phase = c.esc.random_frame_phase ? rng.uniform() : 0.0;
  d.imu_seed = static_cast<std::uint64_t>(rng.uniform() * 0x1.0p53);
  d.calibration_seed = static_cast<std::uint64_t>(rng.uniform() * 0x1.0p53);
  return d;
}

BenchStepper::BenchStepper(const SimConfig& c, const BenchStart& start)
    : c_(c),
      plant_(c.plant),
      model_{&plant_, {&c.rotor[0], &c.rotor[1]}, {}},
      aero_{{c.rotor[0].thrust_coeff_n_s2, c.rotor[1].thrust_coeff_n_s2}},
      step_(rig_step(model_.rotor, c.loop.plant_step_s)),
      integrator_(start.integrator),
      imu_(c.imu, c.loop.control_period_s, start.imu_seed),
      control_period_s_(c.loop.control_period_s),
      plant_step_s_(c.loop.plant_step_s),
      imu_delay_s_(dlpf_setting(c.imu.dlpf_cfg).delay_s),
      frame_anchor_s_(start.frame_anchor_s),
      substeps_(static_cast<int>(std::lround(control_period_s_ / plant_step_s_))),
      delay_steps_(static_cast<int>(std::lround(c.loop.compute_delay_s / plant_step_s_))),
      need_accel_(c.imu.lever_arm_m != 0.0),  // θ'' only matters with a lever arm
      has_torque_(!c.disturbance.torque_impulses.empty()),
      period_(start.period) {
  model_.bar = bar_constants(plant_, aero_);
  x_.theta_rad = start.theta_rad;
  x_.rate_rad_s = start.rate_rad_s;
  for (int i = 0; i < 2; ++i) {
    max_speed_[i] = max_speed_rad_s(c.rotor[i]);
    esc_[i].phase = start.esc_phase[i];
    esc_[i].latched_us = esc_[i].requested_us = start.pulse_us[i];
    hold_.steady_speed_rad_s[i] = steady_speed_rad_s(start.pulse_us[i], c.rotor[i]);
    x_.speed_rad_s[i] = start.rotors_at_speed ? hold_.steady_speed_rad_s[i] : 0.0;
  }
  history_.assign(static_cast<std::size_t>(std::ceil(imu_delay_s_ / plant_step_s_)) + 3, truth());
  use_payload_of(time_s());
}

void BenchStepper::set_frame_rate_hz(int i, double rate_hz) noexcept {
  Esc& e = esc_[i];
  const double period = rate_hz > 0.0 ? 1.0 / rate_hz : 0.0;
  if (period == e.frame_period_s) return;
  e.frame_period_s = period;
  if (period == 0.0) return update_next_latch();
  const double t = time_s();
  e.next_frame_s = frame_anchor_s_ +
                   (e.phase + std::ceil((t - frame_anchor_s_ - 1e-12) / period - e.phase)) * period;
  update_next_latch();
}

void BenchStepper::update_next_latch() noexcept {
  next_latch_s_ = std::numeric_limits<double>::infinity();
  for (const Esc& e : esc_)
    if (e.frame_period_s != 0.0) next_latch_s_ = std::min(next_latch_s_, e.next_frame_s);
}

void BenchStepper::restart_imu_noise(std::uint64_t seed) {
  imu_ = Imu(c_.imu, control_period_s_, seed);
}

ImuSample BenchStepper::sample_imu() noexcept { return imu_.sample(delayed_truth()); }

void BenchStepper::use_payload_of(double t_s) noexcept {
  const PayloadStep* payload = active_payload(c_.disturbance, t_s);
  if (payload == payload_) return;
  payload_ = payload;
  plant_.payload_mass_kg = payload != nullptr ? payload->mass_kg : c_.plant.payload_mass_kg;
  plant_.payload_position_m =
      payload != nullptr ? payload->position_m : c_.plant.payload_position_m;
  model_.bar = bar_constants(plant_, aero_);
}

// Inline in prepare_step(), like the rest of the per-step bookkeeping.
[[gnu::always_inline]] inline void BenchStepper::latch(Esc& e, int i, double t_s) noexcept {
  if (e.frame_period_s == 0.0 || t_s + 1e-12 < e.next_frame_s) return;
  e.latched_us = e.requested_us;
  hold_.steady_speed_rad_s[i] = steady_speed_rad_s(e.requested_us, c_.rotor[i], max_speed_[i]);
  while (e.next_frame_s <= t_s + 1e-12) e.next_frame_s += e.frame_period_s;
}

namespace {
ImuTruth truth_of(const RigModel& model, const RigState& x, const RigHold& hold,
                  bool need_accel) noexcept {
  const double accel = need_accel ? model.derivatives(x, hold).rate_rad_s : 0.0;
  return {x.theta_rad, x.rate_rad_s, accel, 0.5 * (x.speed_rad_s[0] + x.speed_rad_s[1])};
}
}  // namespace

ImuTruth BenchStepper::truth() const noexcept { return truth_of(model_, x_, hold_, need_accel_); }

// Linear interpolation between the two plant steps around now − delay.
ImuTruth BenchStepper::delayed_truth() const noexcept {
  const double back = imu_delay_s_ / plant_step_s_;
  const auto whole = static_cast<std::size_t>(back);
  const double frac = back - static_cast<double>(whole);
  const std::size_t n = history_.size();
  const ImuTruth& a = history_[(head_ + n - (whole % n)) % n];
  const ImuTruth& b = history_[(head_ + n - ((whole + 1) % n)) % n];
  auto lerp = [frac](double p, double q) { return p + frac * (q - p); };
  return {lerp(a.theta_rad, b.theta_rad), lerp(a.rate_rad_s, b.rate_rad_s),
          lerp(a.accel_rad_s2, b.accel_rad_s2),
          lerp(a.mean_rotor_speed_rad_s, b.mean_rotor_speed_rad_s)};
}

void BenchStepper::step_reference() noexcept {
  const double h = plant_step_s_ / static_cast<double>(integrator_.substeps);
  for (int n = 0; n < integrator_.substeps; ++n)
    x_ = rk4_step(x_, h, [&](const RigState& s) { return model_.derivatives(s, hold_); });
}

// Inline in both period loops: out of line, the calls cost more than the bookkeeping.
[[gnu::always_inline]] inline void BenchStepper::prepare_step(
    int j, double tj, const double requested_pulse_us[2]) noexcept {
  if (j == delay_steps_) {
    for (int i = 0; i < 2; ++i) esc_[i].requested_us = requested_pulse_us[i];
  }
  // One test per step for both ESCs' frames; latch() tests each as before.
  if (!(tj + 1e-12 < next_latch_s_)) {
    for (int i = 0; i < 2; ++i) latch(esc_[i], i, tj);
    update_next_latch();
  }
  if (has_torque_) hold_.disturbance_torque_n_m = disturbance_torque_n_m(c_.disturbance, tj);
}

[[gnu::always_inline]] inline bool BenchStepper::next_history_slot(int j) noexcept {
  if (++head_ == history_.size()) head_ = 0;  // every plant step: no division
  // The IMU reads the history at a period's start only, and the period's last n steps fill
  // all n entries of the ring: the steps before them need not be stored.
  return j >= substeps_ - static_cast<int>(history_.size());
}

[[gnu::always_inline]] inline void BenchStepper::record_step(int j, const RigState& x) noexcept {
  if (next_history_slot(j)) history_[head_] = truth_of(model_, x, hold_, need_accel_);
}

[[gnu::always_inline]] inline void BenchStepper::finish_period(const RigState& x) noexcept {
  x_ = x;
  ++period_;
  use_payload_of(time_s());
}

void BenchStepper::advance_period(const double requested_pulse_us[2]) noexcept {
  const double t = time_s();
  const double h = plant_step_s_;
  // sin θ and cos θ, carried through the period's steps by angle addition, start from the
  // series each period: what they accumulate in rounding stays within 20 steps.
  // The state stays in registers through the period (a store into the history, a double,
  // could alias the member), so the steps' dependency chain does not pass through memory.
  RigState x = x_;
  SineCosine sc = bar_sine_cosine(x.theta_rad);
  for (int j = 0; j < substeps_; ++j) {
    prepare_step(j, t + static_cast<double>(j) * h, requested_pulse_us);
    if (integrator_.reference_rk4) {
      x_ = x;
      step_reference();
      x = x_;
    } else {
      x = model_.step(x, hold_, step_, sc);
    }
    record_step(j, x);
  }
  finish_period(x);
}

bool BenchStepper::can_pair(const BenchStepper& a, const BenchStepper& b) noexcept {
  return !a.integrator_.reference_rk4 && !b.integrator_.reference_rk4 && a.substeps_ == b.substeps_;
}

void BenchStepper::advance_periods(BenchStepper* const benches[2],
                                   const double* const requested_pulse_us[2]) noexcept {
  const RigModel* const models[2] = {&benches[0]->model_, &benches[1]->model_};
  const RigStep* const steps[2] = {&benches[0]->step_, &benches[1]->step_};
  const RigPair pair(models, steps);
  double t[2];
  RigState x[2];
  SineCosine sc[2];
  for (int l = 0; l < 2; ++l) {
    t[l] = benches[l]->time_s();
    x[l] = benches[l]->x_;
    sc[l] = bar_sine_cosine(x[l].theta_rad);
  }
  // The lanes stay in registers through the period; a lane is unpacked only where the delay
  // line stores it.
  RigLanes lanes = RigLanes::of(x, sc);
  for (int j = 0; j < benches[0]->substeps_; ++j) {
    for (int l = 0; l < 2; ++l) {
      BenchStepper& b = *benches[l];
      b.prepare_step(j, t[l] + static_cast<double>(j) * b.plant_step_s_, requested_pulse_us[l]);
    }
    const RigHold holds[2] = {benches[0]->hold_, benches[1]->hold_};
    pair.step(holds, lanes);
    for (int l = 0; l < 2; ++l) {
      BenchStepper& b = *benches[l];
      if (b.next_history_slot(j))
        b.history_[b.head_] = truth_of(b.model_, lanes.state(l), b.hold_, b.need_accel_);
    }
  }
  for (int l = 0; l < 2; ++l) benches[l]->finish_period(lanes.state(l));
}

}  // namespace sim
