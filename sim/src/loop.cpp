#include "sim/loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "sim/rig.hpp"
#include "sim/rng.hpp"
#include "sim/units.hpp"

namespace sim {

namespace {

struct TruthSample {
  double theta, rate, accel, mean_speed;
};

// Recent true motion at every plant step, so the IMU can read it `delay` seconds late.
class History {
 public:
  History(double step_s, double max_delay_s, const TruthSample& initial)
      : step_s_(step_s),
        samples_(static_cast<std::size_t>(std::ceil(max_delay_s / step_s)) + 3, initial) {}
  void push(const TruthSample& s) noexcept {
    if (++head_ == samples_.size()) head_ = 0;  // every plant step: no division
    samples_[head_] = s;
  }
  // Linear interpolation between the two plant steps around now − delay.
  TruthSample delayed(double delay_s) const noexcept {
    const double back = delay_s / step_s_;
    const auto whole = static_cast<std::size_t>(back);
    const double frac = back - static_cast<double>(whole);
    const TruthSample& a = at(whole);
    const TruthSample& b = at(whole + 1);
    auto lerp = [frac](double x, double y) { return x + frac * (y - x); };
    return {lerp(a.theta, b.theta), lerp(a.rate, b.rate), lerp(a.accel, b.accel),
            lerp(a.mean_speed, b.mean_speed)};
  }

 private:
  const TruthSample& at(std::size_t back) const noexcept {
    const std::size_t n = samples_.size();
    return samples_[(head_ + n - (back % n)) % n];
  }
  double step_s_;
  std::vector<TruthSample> samples_;
  std::size_t head_ = 0;
};

// The paper's V and V' (§2.2, Eqs. 6 and 9) on the true state. J includes a payload; b is the
// damping the plant applies at these rotor speeds (bearing + heave; bearing only when linear).
// On the nonlinear plant V' is the paper's expression, not the exact dV/dt (sin θ, Coulomb
// friction and the stops are not in it).
struct Lyapunov {
  double value_j, rate_w;
};
Lyapunov lyapunov(const RigState& x, const BarInput& in, const PlantParams& p,
                  const BarConstants& bar) noexcept {
  const double inertia = 1.0 / bar.inv_inertia;
  const double u = p.arm_m * (in.thrust_n[0] - in.thrust_n[1]);
  const double b = p.bearing_damping_n_m_s_per_rad + aero_damping(in, p, bar);
  const double w = x.rate_rad_s;
  return {0.5 * inertia * w * w + 0.5 * p.restoring_n_m_per_rad * x.theta_rad * x.theta_rad,
          -b * w * w + u * w};
}

struct EscChannel {
  double frame_period_s;
  double next_frame_s;
  double latched_pulse_us;
};

}  // namespace

MetricsWindow metrics_window(const SimConfig& c) {
  const Trajectory trajectory(c.trajectory);
  MetricsWindow w;
  w.sample_period_s = c.loop.control_period_s;
  w.eval_start_s = c.metrics.eval_start_s;
  w.move_start_s = trajectory.last_move_start_s();
  w.move_from_deg = rad_to_deg(trajectory.last_move_from_rad());
  w.move_to_deg = rad_to_deg(trajectory.final_rad());
  w.steady_window_s = c.metrics.steady_window_s;
  return w;
}

TrialResult run_trial(const SimConfig& c, Controller& controller) {
  TrialResult result;
  run_trial(c, controller, Recording::Trace, result);
  return result;
}

void run_trial(const SimConfig& c, Controller& controller, Recording recording,
               TrialResult& result) {
  const LoopParams& lp = c.loop;
  const double h = lp.plant_step_s;
  const double ts = lp.control_period_s;
  const auto substeps = static_cast<int>(std::lround(ts / h));
  const auto delay_steps = static_cast<int>(std::lround(lp.compute_delay_s / h));
  const auto samples = static_cast<std::size_t>(std::floor(lp.duration_s / ts + 1e-9)) + 1;

  // Settling periods before t = 0 (reference held at its initial value, nothing recorded), so
  // a trial starts from the balanced bar a real experiment starts from.
  const auto settle = static_cast<std::ptrdiff_t>(std::lround(lp.settle_s / ts));
  Rng rng(c.seed);
  PlantParams plant = c.plant;
  RigModel model{&plant, {&c.rotor[0], &c.rotor[1]}, {}};
  const RotorAero aero{{c.rotor[0].thrust_coeff_n_s2, c.rotor[1].thrust_coeff_n_s2}};
  model.bar = bar_constants(plant, aero);

  // ESC frames run on their own clocks: a random phase per ESC unless disabled.
  EscChannel esc[2];
  RigHold hold;
  RigState x;
  x.theta_rad = std::isnan(lp.initial_theta_rad) ? c.trajectory.initial_rad : lp.initial_theta_rad;
  for (int i = 0; i < 2; ++i) {
    const double phase = c.esc.random_frame_phase ? rng.uniform() : 0.0;
    esc[i].frame_period_s = 1.0 / c.esc.frame_rate_hz;
    esc[i].next_frame_s = -static_cast<double>(settle) * ts + phase * esc[i].frame_period_s;
    const double base =
        quantise_pulse_us(duty_to_pulse_us(lp.base_duty_pct[i], c.window), c.esc.pulse_quantum_us);
    esc[i].latched_pulse_us = base;
    hold.steady_speed_rad_s[i] = steady_speed_rad_s(base, c.rotor[i]);
    x.speed_rad_s[i] = lp.start_rotors_at_base ? hold.steady_speed_rad_s[i] : 0.0;
  }
  double requested_pulse[2] = {esc[0].latched_pulse_us, esc[1].latched_pulse_us};

  const auto imu_seed = static_cast<std::uint64_t>(rng.uniform() * 0x1.0p53);
  Imu imu(c.imu, ts, imu_seed);
  Estimator estimator(c.estimator, ts);
  const double imu_delay_s = dlpf_setting(c.imu.dlpf_cfg).delay_s;
  const bool need_accel = c.imu.lever_arm_m != 0.0;  // θ'' only matters with a lever arm
  auto truth_of = [&](const RigState& s, double disturbance) {
    double accel = 0.0;
    if (need_accel) {
      RigHold now = hold;
      now.disturbance_torque_n_m = disturbance;
      accel = model.derivatives(s, now).rate_rad_s;
    }
    return TruthSample{s.theta_rad, s.rate_rad_s, accel,
                       0.5 * (s.speed_rad_s[0] + s.speed_rad_s[1])};
  };
  History history(h, imu_delay_s, truth_of(x, 0.0));
  const Trajectory trajectory(c.trajectory);
  controller.reset();

  const bool full_trace = recording == Recording::Trace;
  Trace& tr = result.trace;
  tr.clear();
  tr.reserve(samples);
  const PayloadStep* payload = nullptr;
  ImuSample last_good{};
  bool have_good = false;

  for (std::ptrdiff_t k = -settle; k < static_cast<std::ptrdiff_t>(samples); ++k) {
    const double t = static_cast<double>(k) * ts;
    const bool record = k >= 0;

    // A payload step changes the plant's inertia and weight torque from this period on.
    const PayloadStep* now_payload = active_payload(c.disturbance, t);
    if (now_payload != payload) {
      payload = now_payload;
      plant.payload_mass_kg = payload != nullptr ? payload->mass_kg : c.plant.payload_mass_kg;
      plant.payload_position_m =
          payload != nullptr ? payload->position_m : c.plant.payload_position_m;
      model.bar = bar_constants(plant, aero);
    }

    // Sensor and estimator.
    const TruthSample seen = history.delayed(imu_delay_s);
    ImuSample sample = imu.sample({seen.theta, seen.rate, seen.accel, seen.mean_speed});
    const SensorDropout* dropout = active_dropout(c.disturbance, t);
    if (dropout != nullptr) {
      sample = dropout->mode == DropoutMode::Zero || !have_good ? ImuSample{} : last_good;
    } else {
      last_good = sample;
      have_good = true;
    }
    const double estimate = estimator.update(sample);

    // Controller (or the forced-rotor override).
    const double reference = trajectory.reference_rad(t);
    RotorCommand command = controller.update(reference, estimate, ts);
    const bool forced = forced_duties(c.disturbance, t, command.duty_pct);
    double new_pulse[2];
    for (int i = 0; i < 2; ++i) {
      new_pulse[i] = quantise_pulse_us(duty_to_pulse_us(command.duty_pct[i], c.window),
                                       c.esc.pulse_quantum_us);
    }

    if (record) {
      tr.t_s.push_back(t);
      tr.reference_deg.push_back(rad_to_deg(reference));
      tr.theta_deg.push_back(rad_to_deg(x.theta_rad));
      tr.theta_est_deg.push_back(rad_to_deg(estimate));
      for (int i = 0; i < 2; ++i)
        tr.duty_pct[i].push_back(std::clamp(command.duty_pct[i], 0.0, 100.0));
    }
    if (record && full_trace) {
      tr.rate_deg_s.push_back(rad_to_deg(x.rate_rad_s));
      tr.gyro_dps.push_back(rad_to_deg(sample.gyro_rad_s));
      tr.accel_angle_deg.push_back(rad_to_deg(sample.accel_angle_rad));
      for (int i = 0; i < 2; ++i) {
        tr.pulse_us[i].push_back(new_pulse[i]);
        tr.speed_rad_s[i].push_back(x.speed_rad_s[i]);
        tr.thrust_n[i].push_back(thrust_n(x.speed_rad_s[i], c.rotor[i]));
      }
      const double torque_now = disturbance_torque_n_m(c.disturbance, t);
      tr.disturbance_torque_n_m.push_back(torque_now);
      const Lyapunov v = lyapunov(x, model.bar_input(x, torque_now), plant, model.bar);
      tr.energy_j.push_back(v.value_j);
      tr.energy_rate_w.push_back(v.rate_w);
      const ControllerStatus status = controller.status();
      tr.ctrl_error_rate_deg_s.push_back(status.error_rate_deg_s);
      tr.ctrl_error_integral_deg_s.push_back(status.error_integral_deg_s);
      tr.ctrl_saturated.push_back(status.saturated ? 1 : 0);
      tr.forced.push_back(forced ? 1 : 0);
      tr.dropout.push_back(dropout != nullptr ? 1 : 0);
    }
    if (k + 1 == static_cast<std::ptrdiff_t>(samples)) break;

    // Plant over one control period.
    for (int j = 0; j < substeps; ++j) {
      const double tj = t + static_cast<double>(j) * h;
      if (j == delay_steps) {
        requested_pulse[0] = new_pulse[0];
        requested_pulse[1] = new_pulse[1];
      }
      for (int i = 0; i < 2; ++i) {
        if (tj + 1e-12 >= esc[i].next_frame_s) {
          esc[i].latched_pulse_us = requested_pulse[i];
          hold.steady_speed_rad_s[i] = steady_speed_rad_s(requested_pulse[i], c.rotor[i]);
          while (esc[i].next_frame_s <= tj + 1e-12) esc[i].next_frame_s += esc[i].frame_period_s;
        }
      }
      hold.disturbance_torque_n_m = disturbance_torque_n_m(c.disturbance, tj);
      x = model.step(x, h, hold);
      history.push(truth_of(x, hold.disturbance_torque_n_m));
    }
  }

  const MetricsWindow w = metrics_window(c);
  result.truth = compute_metrics(tr.t_s, tr.reference_deg, tr.theta_deg, w);
  result.estimate = compute_metrics(tr.t_s, tr.reference_deg, tr.theta_est_deg, w);
}

}  // namespace sim
