#include "trial.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "core/models/tsk2_model.hpp"
#include "sil/decoding_sink.hpp"
#include "sim/metrics.hpp"
#include "sim/units.hpp"

namespace fw::sil {

::sim::TskModel to_sim_model(const TskModel& m) {
  ::sim::TskModel s;
  s.name = "firmware";
  s.description = "the firmware's TSK model (fw::TskModel) in the simulator's form";
  s.input_min_deg = -static_cast<double>(m.range_deg);
  s.input_max_deg = static_cast<double>(m.range_deg);
  s.rate_filter_s = static_cast<double>(m.rate_filter_s);
  s.integral_limit_deg_s = static_cast<double>(m.integral_limit_deg_s);
  s.integral_band_deg = static_cast<double>(m.integral_band_deg);
  for (std::size_t j = 0; j < kTskRotors; ++j) {
    s.fallback_duty_pct[j] = static_cast<double>(m.fallback_pct[j]);
  }
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    const tsk::Term<float> t = model_term(m, i);
    ::sim::TskRule r;
    r.name = "term" + std::to_string(i);
    r.term = {t.shape,
              static_cast<double>(t.a),
              static_cast<double>(t.b),
              static_cast<double>(t.c),
              static_cast<double>(t.d),
              static_cast<double>(t.height)};
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      const TskRuleConsequent& c = m.rule[i][j];
      r.consequent[j][0] = static_cast<double>(c.offset_pct);
      r.consequent[j][1] = static_cast<double>(c.error_pct_per_deg);
      r.consequent[j][2] = static_cast<double>(c.rate_pct_per_deg_s);
      r.consequent[j][3] = static_cast<double>(c.integral_pct_per_deg_s);
    }
    s.rules.push_back(r);
  }
  return s;
}

::sim::SimConfig firmware_matched(::sim::SimConfig c, const Params& p, const FlightConfig& f) {
  c.mapping.base_us[0] = static_cast<double>(p.pulse_base1_us);
  c.mapping.base_us[1] = static_cast<double>(p.pulse_base2_us);
  c.mapping.authority_us = static_cast<double>(p.authority_us);
  c.mapping.min_us = static_cast<double>(p.pulse_min_us);
  c.mapping.max_us = static_cast<double>(p.pulse_max_us);
  c.estimator.kind = ::sim::EstimatorKind::Complementary;
  c.estimator.alpha = static_cast<double>(p.alpha);
  c.loop.control_period_s = static_cast<double>(f.period_us) * 1e-6;
  c.esc.frame_rate_hz = static_cast<double>(f.esc.frame_hz);
  c.imu.dlpf_cfg = f.imu.dlpf_cfg;
  c.imu.gyro_range_dps = 250.0 * std::ldexp(1.0, f.imu.gyro_fs_sel);
  c.imu.accel_range_g = 2.0 * std::ldexp(1.0, f.imu.accel_afs_sel);
  c.calibration.gyro_samples = static_cast<int>(f.calibration.gyro_samples);
  c.calibration.level_samples = static_cast<int>(f.calibration.level_samples);
  c.calibration.gyro_spread_dps = static_cast<double>(f.calibration.gyro_spread_dps);
  c.calibration.level_spread_deg = static_cast<double>(f.calibration.level_spread_deg);
  return c;
}

std::vector<std::string> sil_unsupported(const ::sim::SimConfig& c) {
  std::vector<std::string> why;
  if (c.estimator.kind != ::sim::EstimatorKind::Complementary) {
    why.push_back("estimator.kind: the firmware has the complementary filter only");
  }
  for (const ::sim::Move& m : c.trajectory.moves) {
    if (m.shape == ::sim::MoveShape::Cubic) {
      why.push_back("trajectory.move.shape: the firmware's traj is parabolic or a step");
    }
  }
  if (!c.disturbance.forced_rotors.empty()) {
    why.push_back("disturbance.forced_rotors: overrides the controller inside the simulator");
  }
  if (c.calibration.level_hold_deg != 0.0) {
    why.push_back("calibration.level_hold_deg: the SIL bar hangs level for `cal level`");
  }
  if (!c.disturbance.sensor_dropouts.empty()) {
    why.push_back("disturbance.sensor_dropout: the firmware's IMU failsafe would cut the motors");
  }
  return why;
}

namespace {

constexpr double kBootS = 0.5;        // disarmed cycles before `arm` (estimator running)
constexpr double kPositionS = 2.0;    // `traj 0 θ0 2`: from level to the initial angle
constexpr double kPreHoldS = 1.0;     // hold at θ0 before the settle phase
constexpr int kHeartbeatCycles = 10;  // `ping` every 0.2 s while armed
constexpr int kAfterDisarm = 5;       // cycles after the final `disarm`

long periods(double seconds, double ts) { return std::lround(seconds / ts); }

std::string format_traj(double from_deg, double to_deg, double tf_s) {
  char body[64];
  std::snprintf(body, sizeof body, "traj %.4f %.4f %.4f", from_deg, to_deg, tf_s);
  return body;
}

}  // namespace

SilTrial run_sil_trial(const ::sim::SimConfig& config, const TskModel& model) {
  if (config.controller.kind != ::sim::ControllerKind::Tsk) {
    SilTrial out;
    out.problems.push_back("controller.kind: SIL flies the firmware's TSK model");
    return out;
  }
  return run_sil_trial(config, FirmwareProfile{&model, &kTsk2Model, nullptr, 0});
}

SilTrial run_sil_trial(const ::sim::SimConfig& config, const FirmwareProfile& profile) {
  SilTrial out;
  out.problems = sil_unsupported(config);
  if (!out.problems.empty()) return out;
  const ::sim::SimConfig c = firmware_matched(config);
  const double ts = c.loop.control_period_s;
  const double theta0_deg = ::sim::rad_to_deg(c.trajectory.initial_rad);
  const long settle = periods(c.loop.settle_s, ts);
  const long k_arm = -settle - periods(kBootS + kPositionS + kPreHoldS, ts);
  const long k_first = k_arm - periods(kBootS, ts);
  const long k_position = k_arm + 1;
  // Before the boot cycles: one cycle (the IMU is judged), then the calibrations (a repeated
  // one shortens the boot cycles; past `arm`'s cycle it is reported as not armed).
  const long k_power_on =
      k_first - 1 - static_cast<long>(c.calibration.level_samples + c.calibration.gyro_samples);
  const auto samples = static_cast<long>(std::floor(c.loop.duration_s / ts + 1e-9)) + 1;

  const ::sim::TrialDraws draws = ::sim::trial_draws(c);
  WorldStart start;
  start.time_s = static_cast<double>(k_power_on) * ts;
  DecodingSink link;
  Bench bench(c, start, link);
  if (!bench.begin(profile)) out.problems.push_back("firmware begin() failed");
  // The calibrations see the pure simulation's calibration samples, one for one; then another
  // stream until the settle phase.
  bench.cycle();
  bench.world().restart_imu_noise(draws.calibration_seed);
  const Result calibrated = bench.calibrate();
  if (calibrated != Result::Ok) {
    out.problems.push_back("the calibration was refused (result " +
                           std::to_string(static_cast<int>(calibrated)) + ")");
  }
  bench.world().restart_imu_noise(::sim::mix_seed(draws.imu_seed));

  auto command = [&](const std::string& body, long k) {
    const std::size_t before = link.acks().size();
    bench.send(body.c_str());
    if (link.acks().size() != before + 1 || link.acks().back().result != 0) {
      out.problems.push_back(
          "'" + body + "' at t = " + std::to_string(static_cast<double>(k) * ts) +
          " s was refused (result " +
          std::to_string(link.acks().empty() ? -1 : link.acks().back().result) + ")");
    }
  };

  std::size_t next_move = 0;
  double from_deg = theta0_deg;
  for (long k = std::lround(bench.world().time_s() / ts); k < samples; ++k) {
    if (k == k_arm) command("arm", k);
    if (k == k_position && theta0_deg != 0.0) command(format_traj(0.0, theta0_deg, kPositionS), k);
    if (k == -settle) bench.world().restart_imu_noise(draws.imu_seed);
    while (next_move < c.trajectory.moves.size() &&
           periods(c.trajectory.moves[next_move].start_s, ts) == k) {
      const ::sim::Move& m = c.trajectory.moves[next_move++];
      const double to_deg = ::sim::rad_to_deg(m.target_rad);
      const double tf = m.shape == ::sim::MoveShape::Step ? 0.0 : m.duration_s;
      command(format_traj(from_deg, to_deg, tf), k);
      from_deg = to_deg;
    }
    if (k > k_arm && (k - k_arm) % kHeartbeatCycles == 0) command("ping", k);
    if (!bench.cycle()) out.problems.push_back("the firmware's scheduler skipped a cycle");
    if (k >= 0) out.records.push_back(bench.last());
    if (k >= k_arm && bench.firmware().state() != State::Armed && out.problems.empty()) {
      out.problems.push_back("not armed at t = " + std::to_string(static_cast<double>(k) * ts) +
                             " s (fault " +
                             std::to_string(static_cast<int>(bench.firmware().fault())) + ")");
    }
  }
  command("disarm", samples);
  for (int i = 0; i < kAfterDisarm; ++i) bench.cycle();
  out.idle_after_disarm = bench.motors_idle() && bench.firmware().state() == State::Disarmed;
  out.telemetry_frames = link.telemetry_frames();
  out.rejected_frames = link.stats().rejected();

  std::vector<double> t, r, y, e, u1, u2;
  for (const CycleRecord& rec : out.records) {
    t.push_back(rec.t_s);
    r.push_back(static_cast<double>(rec.telemetry.ref_deg));
    y.push_back(rec.theta_deg);
    e.push_back(static_cast<double>(rec.telemetry.theta_deg));
    u1.push_back(static_cast<double>(rec.telemetry.u1_pct));
    u2.push_back(static_cast<double>(rec.telemetry.u2_pct));
  }
  const ::sim::MetricsWindow w = ::sim::metrics_window(c);
  out.truth = ::sim::compute_metrics(t, r, y, w);
  out.estimate = ::sim::compute_metrics(t, r, e, w);
  // The firmware's commands, every cycle (the SIL rig has no forced-rotor override).
  ::sim::compute_effort(u1, u2, {}, w.sample_period_s, out.truth);
  ::sim::copy_effort(out.truth, out.estimate);
  return out;
}

::sim::TrialResult run_pure_sim(const ::sim::SimConfig& config, const TskModel& model) {
  const ::sim::SimConfig c = firmware_matched(config);
  ::sim::Issues issues;
  std::unique_ptr<::sim::TskController> controller =
      ::sim::TskController::create(to_sim_model(model), issues);
  if (!controller) {
    throw std::runtime_error("firmware model rejected by the simulator: " +
                             (issues.empty() ? std::string("?") : issues.front().message));
  }
  return ::sim::run_trial(c, *controller);
}

}  // namespace fw::sil
