#include "sim/loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "sim/bench_stepper.hpp"
#include "sim/units.hpp"

namespace sim {

namespace {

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

// Where the bar rests with the motors off: hanging level, or on a stop when it is inverted.
double rest_angle_rad(const PlantParams& p) noexcept {
  return p.restoring_n_m_per_rad >= 0.0 ? 0.0 : -p.stop_angle_rad;
}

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
  run_trial(c, controller, recording, result, PlantIntegrator{});
}

namespace {

// One trial between its control periods: the bench, sensor path and controller of run_trial(),
// so that two trials can advance their plant periods together.
class TrialRun {
 public:
  TrialRun(const SimConfig& c, Controller& controller, Recording recording, TrialResult& result,
           const PlantIntegrator& integrator)
      : c_(c),
        controller_(controller),
        result_(result),
        full_trace_(recording == Recording::Trace),
        ts_(c.loop.control_period_s),
        samples_(static_cast<std::ptrdiff_t>(std::floor(c.loop.duration_s / ts_ + 1e-9)) + 1),
        // Settling periods before t = 0 (reference held at its initial value, nothing
        // recorded), so a trial starts from the balanced bar a real experiment starts from.
        // The ESC frame grids start with them, each at its own random phase unless disabled.
        k_(-static_cast<std::ptrdiff_t>(std::lround(c.loop.settle_s / ts_))),
        bench_(c, start(c, result, integrator, k_)),
        estimator_(c.estimator, ts_),
        trajectory_(c.trajectory) {
    for (int i = 0; i < 2; ++i) bench_.set_frame_rate_hz(i, c.esc.frame_rate_hz);
    controller_.reset();
    Trace& tr = result_.trace;
    tr.clear();
    tr.reserve(static_cast<std::size_t>(samples_));
  }

  /// Whether two runs can advance their periods together: the same periods, benches that pair.
  bool pairs_with(const TrialRun& o) const noexcept {
    return k_ == o.k_ && samples_ == o.samples_ && BenchStepper::can_pair(bench_, o.bench_);
  }

  /// The control period at t_k: sensor, estimator, controller, recording. False at the last
  /// sample (no plant period follows), else pulse() is what the period's ESCs are asked for.
  bool control();
  BenchStepper& bench() noexcept { return bench_; }
  const double* pulse() const noexcept { return new_pulse_; }
  /// The metrics, once control() returned false.
  void finish() {
    const MetricsWindow w = metrics_window(c_);
    const Trace& tr = result_.trace;
    result_.truth = compute_metrics(tr.t_s, tr.reference_deg, tr.theta_deg, w);
    result_.estimate = compute_metrics(tr.t_s, tr.reference_deg, tr.theta_est_deg, w);
    // The effort is the duties' alone, the same for truth and estimate: computed once.
    compute_effort(tr.duty_pct[0], tr.duty_pct[1], tr.forced, ts_, result_.truth);
    copy_effort(result_.truth, result_.estimate);
  }

 private:
  static BenchStart start(const SimConfig& c, TrialResult& result,
                          const PlantIntegrator& integrator, std::ptrdiff_t first_period) {
    const double ts = c.loop.control_period_s;
    const TrialDraws draws = trial_draws(c);
    // The calibration phase, on a noise stream of its own. The trial's sensor starts again from
    // the true bias, so the residual at t = −settle is the walk over the calibration's own
    // samples, as large as a walk since a calibration just finished would leave.
    Imu calibration_imu(c.imu, ts, draws.calibration_seed);
    result.calibration = calibrate(calibration_imu, c.calibration, rest_angle_rad(c.plant));
    BenchStart start;
    start.period = first_period;
    start.frame_anchor_s = static_cast<double>(first_period) * ts;
    start.theta_rad =
        std::isnan(c.loop.initial_theta_rad) ? c.trajectory.initial_rad : c.loop.initial_theta_rad;
    for (int i = 0; i < 2; ++i) {
      start.esc_phase[i] = draws.esc_phase[i];
      start.pulse_us[i] =
          quantise_pulse_us(c.mapping.pulse_us(i, c.loop.base_duty_pct[i]), c.esc.pulse_quantum_us);
    }
    start.rotors_at_speed = c.loop.start_rotors_at_base;
    start.imu_seed = draws.imu_seed;
    start.integrator = integrator;
    return start;
  }

  const SimConfig& c_;
  Controller& controller_;
  TrialResult& result_;
  bool full_trace_;
  double ts_;
  std::ptrdiff_t samples_, k_;
  BenchStepper bench_;
  Estimator estimator_;
  const Trajectory trajectory_;
  ImuSample last_good_{};
  bool have_good_ = false;
  double new_pulse_[2] = {0.0, 0.0};
};

bool TrialRun::control() {
  const SimConfig& c = c_;
  const std::ptrdiff_t k = k_++;
  const double t = static_cast<double>(k) * ts_;
  const bool record = k >= 0;
  Trace& tr = result_.trace;

  const RigState& x = bench_.state();

  // Sensor and estimator.
  ImuSample sample = result_.calibration.corrected(bench_.sample_imu());
  const SensorDropout* dropout = active_dropout(c.disturbance, t);
  if (dropout != nullptr) {
    sample = dropout->mode == DropoutMode::Zero || !have_good_ ? ImuSample{} : last_good_;
  } else {
    last_good_ = sample;
    have_good_ = true;
  }
  const double estimate = estimator_.update(sample);

  // Controller, then the forced-rotor disturbance (override or additive).
  const double reference = trajectory_.reference_rad(t);
  RotorCommand command = controller_.update(reference, estimate, ts_);
  const bool forced = apply_forced_rotors(c.disturbance, t, command.duty_pct);
  for (int i = 0; i < 2; ++i) {
    new_pulse_[i] =
        quantise_pulse_us(c.mapping.pulse_us(i, command.duty_pct[i]), c.esc.pulse_quantum_us);
  }

  if (record) {
    tr.t_s.push_back(t);
    tr.reference_deg.push_back(rad_to_deg(reference));
    tr.theta_deg.push_back(rad_to_deg(x.theta_rad));
    tr.theta_est_deg.push_back(rad_to_deg(estimate));
    for (int i = 0; i < 2; ++i)
      tr.duty_pct[i].push_back(std::clamp(command.duty_pct[i], 0.0, 100.0));
    tr.forced.push_back(forced ? 1 : 0);
  }
  if (record && full_trace_) {
    tr.rate_deg_s.push_back(rad_to_deg(x.rate_rad_s));
    tr.gyro_dps.push_back(rad_to_deg(sample.gyro_rad_s));
    tr.accel_angle_deg.push_back(rad_to_deg(sample.accel_angle_rad));
    for (int i = 0; i < 2; ++i) {
      tr.pulse_us[i].push_back(new_pulse_[i]);
      tr.speed_rad_s[i].push_back(x.speed_rad_s[i]);
      tr.thrust_n[i].push_back(thrust_n(x.speed_rad_s[i], c.rotor[i]));
    }
    const double torque_now = disturbance_torque_n_m(c.disturbance, t);
    tr.disturbance_torque_n_m.push_back(torque_now);
    const RigModel& model = bench_.model();
    const Lyapunov v = lyapunov(x, model.bar_input(x, torque_now), bench_.plant(), model.bar);
    tr.energy_j.push_back(v.value_j);
    tr.energy_rate_w.push_back(v.rate_w);
    const ControllerStatus status = controller_.status();
    tr.ctrl_error_rate_deg_s.push_back(status.error_rate_deg_s);
    tr.ctrl_error_integral_deg_s.push_back(status.error_integral_deg_s);
    tr.ctrl_saturated.push_back(status.saturated ? 1 : 0);
    tr.dropout.push_back(dropout != nullptr ? 1 : 0);
  }
  return k + 1 != samples_;
}

void run_alone(TrialRun& run) {
  while (run.control()) run.bench().advance_period(run.pulse());
  run.finish();
}

}  // namespace

void run_trial(const SimConfig& c, Controller& controller, Recording recording, TrialResult& result,
               const PlantIntegrator& integrator) {
  TrialRun run(c, controller, recording, result, integrator);
  run_alone(run);
}

void run_trial_pair(const SimConfig* const configs[2], Controller* const controllers[2],
                    const Recording recordings[2], TrialResult* const results[2]) {
  TrialRun a(*configs[0], *controllers[0], recordings[0], *results[0], PlantIntegrator{});
  TrialRun b(*configs[1], *controllers[1], recordings[1], *results[1], PlantIntegrator{});
  if (!a.pairs_with(b)) {
    run_alone(a);
    run_alone(b);
    return;
  }
  BenchStepper* const benches[2] = {&a.bench(), &b.bench()};
  const double* const pulses[2] = {a.pulse(), b.pulse()};
  for (;;) {
    const bool more = a.control();
    b.control();  // the same periods: it has more exactly when `a` has
    if (!more) break;
    BenchStepper::advance_periods(benches, pulses);
  }
  a.finish();
  b.finish();
}

}  // namespace sim
