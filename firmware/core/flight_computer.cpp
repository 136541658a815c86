#include "flight_computer.hpp"

#include <cstring>

#include "control/rule_degrees.hpp"
#include "control/units.hpp"
#include "models/tsk2_model.hpp"

namespace fw {
namespace {

static_assert(kTskTerms <= kMaxRules, "the rule-degrees frame holds every rule of the law");

// Each rule's firing degree at the law's input e (control/rule_degrees.hpp).
void rule_degrees(const TskEngine* engine, float e_deg, RuleDegrees& r) noexcept {
  r.count = engine != nullptr
                ? static_cast<std::uint8_t>(control::rule_degrees(*engine, e_deg, r.degree))
                : std::uint8_t{0};
}

}  // namespace

FlightComputer::FlightComputer(const Ports& ports) noexcept
    : ports_(ports), esc_calibration_(ports.esc1, ports.esc2) {}

bool FlightComputer::begin(const FlightConfig& config, const FirmwareProfile& profile,
                           const ProfileEngines& engines) noexcept {
  config_ = config;
  timer_ = LoopTimer(config.period_us);
  bool ok = ports_.esc1.begin(config.esc);  // idle pulses before anything else
  ok = ports_.esc2.begin(config.esc) && ok;
  esc_calibration_.set_durations_ms(config.esc_cal_high_ms, config.esc_cal_low_ms);

  imu_ready_ = ports_.imu.begin(config.imu) == Mpu6050Error::Ok;
  ok = ok && imu_ready_;
  cycle_.set_mounting(config.mounting);
  cycle_.configure(engines.tsk, tsk_settings<float>(*profile.tsk));
  ok = engines.tsk_status == tsk::Status::Ok && ok;
  // The two-input TSK (by default generated from models/tsk2.design.toml); its signals come
  // with the parameters (apply_params). Should it not build, only that law is invalid.
  cycle_.configure_tsk2(engines.tsk2, {});
  tsk2_applied_ = false;
  for (std::size_t i = 0; i < profile.param_count; ++i) {
    const ParamSetting& v = profile.params[i];
    ok = set_param(params_, v.name, v.value, false) == Result::Ok && ok;
  }

  last_command_us_ = ports_.clock.micros();  // link-loss timers count from boot
  watchdog_.start(last_command_us_, config.watchdog_timeout_us);
  calibration_loaded_ = load_calibration(ports_.storage, calibration_);
  if (!calibration_loaded_) calibration_ = Calibration{};
  ports_.imu.set_gyro_bias(calibration_.gyro_bias_rad_s);
  cycle_.set_level_offset_rad(calibration_.level_offset_rad);
  apply_params();
  return ok;
}

void FlightComputer::apply_params() noexcept {
  cycle_.set_alpha(params_.alpha);
  cycle_.select(static_cast<ControllerKind>(static_cast<int>(params_.controller)));
  pulse_map_.base_us[0] = params_.pulse_base1_us;
  pulse_map_.base_us[1] = params_.pulse_base2_us;
  pulse_map_.authority_us = params_.authority_us;
  pulse_map_.min_us = params_.pulse_min_us;
  pulse_map_.max_us = params_.pulse_max_us;
  cycle_.set_pulse_map(pulse_map_);
  cycle_.set_pid(pid_params(params_));
  cycle_.set_reference_shaper(control::deg_to_rad(params_.shaper_rate_deg_s),
                              control::deg_to_rad(params_.shaper_accel_deg_s2));
  cycle_.set_adaptation(adaptive_settings(params_));
  float feedforward[3];
  tsk_feedforward(params_, feedforward);
  cycle_.set_tsk_feedforward(feedforward);
  const control::MamdaniParams<float> mamdani = mamdani_params(params_);
  if (!mamdani_built_ || std::memcmp(&mamdani, &mamdani_built_from_, sizeof mamdani) != 0) {
    cycle_.set_mamdani(mamdani);  // rebuilds the rule base and resets it: only on a change
    mamdani_built_from_ = mamdani;
    mamdani_built_ = true;
  }
  const control::TskSettings<float> tsk2 = tsk2_settings(params_, cycle_.tsk2_law().engine().get());
  if (!tsk2_applied_ || std::memcmp(&tsk2, &tsk2_applied_from_, sizeof tsk2) != 0) {
    cycle_.set_tsk2_settings(tsk2);  // restarts its memory: only on a change
    tsk2_applied_from_ = tsk2;
    tsk2_applied_ = true;
  }
  monitor_.configure(static_cast<std::uint32_t>(params_.stuck_cycles), params_.accel_min_g,
                     params_.accel_max_g);
  supervisor_.set_arm_level_deg(params_.arm_level_deg);
}

bool FlightComputer::poll() noexcept {
  if (!timer_.due(ports_.clock.micros())) return false;
  run_cycle();
  return true;
}

void FlightComputer::run_cycle() noexcept {
  const std::uint32_t start = ports_.clock.micros();
  watchdog_.feed(start);
  const bool on_time = timer_.start_cycle(start);
  if (started_) elapsed_us_ += start - last_start_us_;
  started_ = true;
  last_start_us_ = start;
  const float dt = static_cast<float>(config_.period_us) * 1e-6f;

  ImuSample s;
  const bool read_ok = imu_ready_ && ports_.imu.read(s);
  health_ = monitor_.check(read_ok, s);
  CycleOutput out = last_out_;
  if (health_ == ImuHealth::Ok) {
    out = cycle_.run(s, dt);  // a bad sample never reaches the estimator
    last_out_ = out;
  }
  if (calibrator_.active()) calibration_step(s);

  check_faults(out, !on_time, start);
  ident_step(out);
  drive_outputs(out, start);

  // The period's budget covers sensing, control and output; telemetry (a buffered UART write)
  // goes last so its frame already shows this cycle's time and any overrun failsafe.
  const std::uint32_t took = ports_.clock.micros() - start;
  cycle_us_ = static_cast<std::uint16_t>(took > 0xFFFFu ? 0xFFFFu : took);
  if (took > config_.period_us) {
    supervisor_.trip(Fault::LoopOverrun);
    motor_test_.abort();
    if (!supervisor_.motors_enabled() && !esc_calibration_.active()) idle_outputs();
  }
  send_telemetry(out);
  const ControllerKind kind = cycle_.controller();
  if ((kind == ControllerKind::Tsk || kind == ControllerKind::AdaptiveTsk) &&
      cycle_.controller_valid()) {
    send_rule_degrees(out);
  }
}

void FlightComputer::check_faults(const CycleOutput& out, bool late,
                                  std::uint32_t now_us) noexcept {
  if (health_ == ImuHealth::ReadError) {
    supervisor_.trip(Fault::ImuRead);
  } else if (health_ != ImuHealth::Ok) {
    supervisor_.trip(Fault::ImuImplausible);
  } else if (!out.estimate_valid) {
    supervisor_.trip(Fault::Estimate);
  } else {
    const float theta_deg = control::rad_to_deg(out.theta_rad);
    if (!control::finite(theta_deg)) {
      supervisor_.trip(Fault::Estimate);
    } else if (theta_deg > params_.angle_limit_deg || theta_deg < -params_.angle_limit_deg) {
      supervisor_.trip(Fault::AngleLimit);
    }
    if (out.command.status != 0) supervisor_.trip(Fault::Controller);
  }
  if (late) supervisor_.trip(Fault::LoopOverrun);
  if (supervisor_.motors_enabled() && cycle_.move_running()) {
    const auto timeout_us = static_cast<std::uint32_t>(params_.link_timeout_s * 1e6f);
    if (now_us - last_command_us_ > timeout_us) supervisor_.trip(Fault::LinkTimeout);
  }
  // Link loss while holding: land, as a flight controller does on RC loss, rather than hold
  // on for ever with nobody able to stop it, and rather than drop the bar by cutting the
  // motors.
  if (supervisor_.motors_enabled() && !cycle_.move_running() && !landing_) {
    const auto loss_us = static_cast<std::uint32_t>(params_.link_loss_s * 1e6f);
    if (now_us - last_command_us_ > loss_us) {
      landing_ = true;
      land_start_us_ = now_us;
      land_from_us_[0] = ports_.esc1.last_us();
      land_from_us_[1] = ports_.esc2.last_us();
    }
  }
  if (!supervisor_.motors_enabled()) landing_ = false;
  if (!supervisor_.motors_enabled() && cycle_.move_running()) cycle_.hold(0.0f);
  // A silent station ends the identification manoeuvre, not the flight: the law goes on
  // holding the trim, and the link-loss landing follows if the silence lasts.
  if (ident_.running()) {
    const auto timeout_us = static_cast<std::uint32_t>(params_.link_timeout_s * 1e6f);
    if (now_us - last_command_us_ > timeout_us) ident_.end(IdentStatus::LinkSilent);
  }
  // The motor test stops at any failsafe (remembered while disarmed) and when the station
  // that started it has gone quiet.
  if (motor_test_.active()) {
    const auto timeout_us = static_cast<std::uint32_t>(params_.link_timeout_s * 1e6f);
    if (now_us - last_command_us_ > timeout_us) supervisor_.trip(Fault::LinkTimeout);
    if (supervisor_.fault() != Fault::None) motor_test_.abort();
  }
}

// After this cycle's failsafes, so the cycle that trips one carries no excitation; the
// excitation goes onto the law's duties, so the telemetry's duties are what the rotors were
// commanded.
void FlightComputer::ident_step(CycleOutput& out) noexcept {
  if (!ident_.running()) return;
  if (supervisor_.state() == State::Failsafe) {
    ident_.end(IdentStatus::Failsafe);
  } else if (!supervisor_.motors_enabled()) {
    ident_.end(IdentStatus::Disarmed);
  } else if (landing_) {
    ident_.end(IdentStatus::LinkSilent);
  }
  const float e =
      ident_.step(control::rad_to_deg(out.theta_rad), control::rad_to_deg(out.rate_rad_s));
  if (e != 0.0f) add_excitation(e, pulse_map_, out.command, out.pulse_us);
}

void FlightComputer::drive_outputs(const CycleOutput& out, std::uint32_t now_us) noexcept {
  if (supervisor_.motors_enabled() && landing_) {
    land_step(now_us);
  } else if (supervisor_.motors_enabled()) {
    ports_.esc1.write_us(out.pulse_us[0]);
    ports_.esc2.write_us(out.pulse_us[1]);
  } else if (esc_calibration_.active()) {
    if (esc_calibration_.tick(now_ms()) == EscCalibration::Phase::Done) {
      finish_calibration(CommandCode::CalEsc, Result::Ok);
    }
  } else if (motor_test_.tick(now_ms())) {
    Esc* esc[2] = {&ports_.esc1, &ports_.esc2};
    esc[motor_test_.motor_index()]->write_us(
        pulse_map_.pulse_us(motor_test_.motor_index(), motor_test_.pct()));
    esc[1 - motor_test_.motor_index()]->idle();
  } else {
    idle_outputs();
  }
}

// The landing ramps both pulses linearly from where they were to idle over land_ramp_ms, then
// disarms and records Fault::LinkLost (telemetry shows it; no failsafe to clear).
void FlightComputer::land_step(std::uint32_t now_us) noexcept {
  const std::uint32_t ramp_us = config_.land_ramp_ms * 1000u;
  const std::uint32_t t = now_us - land_start_us_;
  if (t >= ramp_us) {
    disarm();
    supervisor_.trip(Fault::LinkLost);
    return;
  }
  const float left = 1.0f - static_cast<float>(t) / static_cast<float>(ramp_us);
  const float idle = static_cast<float>(config_.esc.idle_us);
  Esc* esc[2] = {&ports_.esc1, &ports_.esc2};
  for (int i = 0; i < 2; ++i) {
    esc[i]->write_us(idle + (static_cast<float>(land_from_us_[i]) - idle) * left);
  }
}

void FlightComputer::idle_outputs() noexcept {
  ports_.esc1.idle();
  ports_.esc2.idle();
}

void FlightComputer::send_telemetry(const CycleOutput& out) noexcept {
  Telemetry& t = telemetry_;
  t.time_ms = now_ms();
  t.seq = seq_++;
  t.ref_deg = control::rad_to_deg(out.ref_rad);
  t.theta_deg = control::rad_to_deg(out.theta_rad);
  t.rate_dps = control::rad_to_deg(out.rate_rad_s);
  t.u1_pct = out.command.duty_pct[0];
  t.u2_pct = out.command.duty_pct[1];
  t.pulse1_us = ports_.esc1.last_us();
  t.pulse2_us = ports_.esc2.last_us();
  t.state = static_cast<std::uint8_t>(supervisor_.state());
  t.fault = static_cast<std::uint8_t>(supervisor_.fault());
  t.controller = static_cast<std::uint8_t>(cycle_.controller());
  t.law_status = out.command.status;
  t.imu_health = static_cast<std::uint8_t>(health_);
  std::uint8_t f = 0;
  if (cycle_.move_running()) f |= kFlagMoveRunning;
  if (calibration_loaded_) f |= kFlagCalibrationLoaded;
  if (esc_calibration_.active()) f |= kFlagEscCalibration;
  if (imu_ready_) f |= kFlagImuReady;
  if (calibrator_.kind() == Calibrator::Kind::Gyro) f |= kFlagGyroCalibration;
  if (calibrator_.kind() == Calibrator::Kind::Level) f |= kFlagLevelCalibration;
  if (landing_) f |= kFlagLanding;
  if (motor_test_.active()) f |= kFlagMotorTest;
  t.flags = f;
  t.excitation_pct = ident_.value_pct();
  t.ident_status = static_cast<std::uint8_t>(ident_.status());
  t.ident_signal = static_cast<std::uint8_t>(ident_.request().signal);
  t.cycle_us = cycle_us_;
  const std::uint32_t rejected = reader_.stats().rejected_total();
  t.rejected = static_cast<std::uint16_t>(rejected > 0xFFFFu ? 0xFFFFu : rejected);
  std::uint8_t frame[kTelemetryFrameSize];
  ports_.link.write(frame, encode_telemetry(t, frame));
}

// Sent after the telemetry frame of the same cycle (same seq), from the law's input e.
void FlightComputer::send_rule_degrees(const CycleOutput& out) noexcept {
  RuleDegrees r;
  r.seq = telemetry_.seq;
  rule_degrees(cycle_.tsk_law().engine().get(), control::rad_to_deg(out.ref_rad - out.theta_rad),
               r);
  std::uint8_t frame[kRuleDegreesFrameSize];
  ports_.link.write(frame, encode_rule_degrees(r, frame));
}

// ---- commands -----------------------------------------------------------------------------------

void FlightComputer::on_byte(std::uint8_t byte) noexcept {
  if (!reader_.feed(byte)) return;
  if (reader_.error() != ParseError::Ok) {
    send_ack(CommandCode::None, static_cast<std::uint8_t>(100 + static_cast<int>(reader_.error())));
    return;
  }
  last_command_us_ = ports_.clock.micros();  // any valid line keeps the link alive
  const Command& c = reader_.command();
  last_result_ = execute(c);
  send_ack(c.code, static_cast<std::uint8_t>(last_result_));
}

Result FlightComputer::execute(const Command& c) noexcept {
  switch (c.code) {
    case CommandCode::Arm: return arm();
    case CommandCode::Disarm: disarm(); return Result::Ok;
    case CommandCode::Stop:
      if (cycle_.move_running()) cycle_.hold(cycle_.last_ref_rad());
      ident_.end(IdentStatus::Stopped);
      if (motor_test_.active()) {
        motor_test_.abort();
        idle_outputs();
      }
      if (supervisor_.state() == State::Calibrating) {
        esc_calibration_.abort();
        calibrator_.cancel();
        supervisor_.end_calibration();
        idle_outputs();
      }
      return Result::Ok;
    case CommandCode::Ping: return Result::Ok;
    case CommandCode::CalGyro: return start_calibration(Calibrator::Kind::Gyro);
    case CommandCode::CalLevel: return start_calibration(Calibrator::Kind::Level);
    case CommandCode::CalEsc: return start_esc_calibration(c.name);
    case CommandCode::Set: {
      const Result r =
          set_param(params_, c.name, c.value[0], supervisor_.state() != State::Disarmed);
      if (r == Result::Ok) apply_params();
      return r;
    }
    case CommandCode::Traj: return start_move(c);
    case CommandCode::Get: return read_param(c.name);
    case CommandCode::Motor: return start_motor_test(c);
    case CommandCode::Ident: return start_ident(c);
    case CommandCode::None: break;
  }
  return Result::WrongState;
}

Result FlightComputer::arm() noexcept {
  ArmCheck check;
  check.theta_deg = control::rad_to_deg(last_out_.theta_rad);
  check.estimate_valid = health_ == ImuHealth::Ok;
  check.outputs_idle = ports_.esc1.at_idle() && ports_.esc2.at_idle() && !esc_calibration_.active();
  check.controller_valid = cycle_.controller_valid();
  const Result r = supervisor_.request_arm(check);
  if (r == Result::Ok) {
    cycle_.reset_law();
    cycle_.hold(0.0f);
  }
  return r;
}

void FlightComputer::disarm() noexcept {
  supervisor_.disarm();
  landing_ = false;
  motor_test_.abort();
  ident_.end(IdentStatus::Disarmed);
  esc_calibration_.abort();
  calibrator_.cancel();
  idle_outputs();
  cycle_.hold(0.0f);
  cycle_.reset_law();
}

Result FlightComputer::start_move(const Command& c) noexcept {
  if (supervisor_.state() != State::Armed || landing_) return Result::WrongState;
  if (ident_.running()) return Result::Busy;  // the manoeuvre holds its trim
  float limit = config_.max_move_deg;
  if (params_.angle_limit_deg < limit) limit = params_.angle_limit_deg;
  for (int i = 0; i < 2; ++i) {
    if (!(c.value[i] >= -limit && c.value[i] <= limit)) return Result::OutOfRange;
  }
  if (!(c.value[2] >= 0.0f && c.value[2] <= config_.max_move_time_s)) return Result::OutOfRange;
  cycle_.start_move(control::deg_to_rad(c.value[0]), control::deg_to_rad(c.value[1]), c.value[2]);
  return Result::Ok;
}

// Only a disarmed, quiet rig: no failsafe remembered since the last disarm, the IMU healthy
// (so the angle limit can stop a bar that swings), no calibration, no landing, no other test.
Result FlightComputer::start_motor_test(const Command& c) noexcept {
  if (supervisor_.state() != State::Disarmed || supervisor_.fault() != Fault::None) {
    return Result::WrongState;
  }
  if (health_ != ImuHealth::Ok) return Result::ImuUnhealthy;
  if (motor_test_.active() || esc_calibration_.active()) return Result::Busy;
  return motor_test_.start(c.value[0], c.value[1], c.value[2], config_.motor_test);
}

// Only an armed rig holding a reference, which becomes the trim: no move, no landing, no
// manoeuvre already running. `ident start` flies the parameters' signal; `ident SIGNAL A D`
// takes its amplitude and duration from the line, the rest from the parameters.
Result FlightComputer::start_ident(const Command& c) noexcept {
  if (supervisor_.state() != State::Armed || landing_) return Result::WrongState;
  if (cycle_.move_running() || ident_.running()) return Result::Busy;
  IdentRequest r;
  if (std::strcmp(c.name, "start") == 0) {
    r = ident_request(params_, static_cast<IdentSignal>(static_cast<int>(params_.ident_signal)));
  } else {
    const IdentSignal signal = std::strcmp(c.name, "steps") == 0  ? IdentSignal::Steps
                               : std::strcmp(c.name, "prbs") == 0 ? IdentSignal::Prbs
                                                                  : IdentSignal::Chirp;
    r = ident_request(params_, signal);
    r.amplitude_pct = c.value[0];
    r.duration_s = c.value[1];
  }
  const float period_s = static_cast<float>(config_.period_us) * 1e-6f;
  return ident_.start(r, control::rad_to_deg(cycle_.last_ref_rad()), period_s);
}

// The value goes out in a parameter frame before the command's acknowledgement.
Result FlightComputer::read_param(const char* name) noexcept {
  std::size_t index = 0;
  ParamValue p;
  const Result r = get_param(params_, name, index, p.value);
  if (r != Result::Ok) return r;
  p.index = static_cast<std::uint8_t>(index);
  std::uint8_t frame[kParamFrameSize];
  ports_.link.write(frame, encode_param(p, frame));
  return Result::Ok;
}

Result FlightComputer::start_calibration(Calibrator::Kind kind) noexcept {
  if (supervisor_.state() == State::Disarmed && health_ != ImuHealth::Ok) {
    return Result::ImuUnhealthy;
  }
  if (motor_test_.active()) return Result::Busy;  // a spinning rotor shakes the samples
  const Result r = supervisor_.begin_calibration();
  if (r != Result::Ok) return r;
  const control::CalibrationProcedure& p = config_.calibration;
  calibrator_.start(kind, kind == Calibrator::Kind::Gyro ? p.gyro_samples : p.level_samples);
  return Result::Ok;
}

Result FlightComputer::start_esc_calibration(const char* token) noexcept {
  if (supervisor_.state() != State::Disarmed) {
    return supervisor_.state() == State::Calibrating ? Result::Busy : Result::WrongState;
  }
  if (std::strcmp(token, kEscCalibrationToken) != 0) return Result::NotConfirmed;
  if (supervisor_.begin_calibration() != Result::Ok) return Result::WrongState;
  if (!esc_calibration_.start(token, now_ms())) {
    supervisor_.end_calibration();
    return Result::NotIdle;
  }
  return Result::Ok;
}

void FlightComputer::calibration_step(const ImuSample& s) noexcept {
  const Calibrator::Kind kind = calibrator_.kind();
  const CommandCode code =
      kind == Calibrator::Kind::Gyro ? CommandCode::CalGyro : CommandCode::CalLevel;
  if (health_ != ImuHealth::Ok) {
    calibrator_.cancel();
    finish_calibration(code, Result::ImuUnhealthy);
    return;
  }
  float v[3] = {0.0f, 0.0f, 0.0f};
  float spread = 0.0f;
  if (kind == Calibrator::Kind::Gyro) {
    for (int i = 0; i < 3; ++i)
      v[i] = control::rad_to_deg(s.gyro_rad_s[i] + calibration_.gyro_bias_rad_s[i]);
    spread = config_.calibration.gyro_spread_dps;
  } else {
    v[0] = control::rad_to_deg(cycle_.accel_angle_rad(s) + calibration_.level_offset_rad);
    spread = config_.calibration.level_spread_deg;
  }
  const Calibrator::Outcome o = calibrator_.add(v, spread);
  if (o == Calibrator::Outcome::Running) return;
  if (o == Calibrator::Outcome::Moved) {
    finish_calibration(code, Result::Moved);
    return;
  }
  Calibration next = calibration_;
  if (kind == Calibrator::Kind::Gyro) {
    for (int i = 0; i < 3; ++i) next.gyro_bias_rad_s[i] = control::deg_to_rad(calibrator_.mean(i));
  } else {
    next.level_offset_rad = control::deg_to_rad(calibrator_.mean(0));
  }
  calibration_ = next;  // in use even if the store fails; the ack says whether it persisted
  ports_.imu.set_gyro_bias(calibration_.gyro_bias_rad_s);
  cycle_.set_level_offset_rad(calibration_.level_offset_rad);
  cycle_.reset_estimator();
  const bool saved = save_calibration(ports_.storage, calibration_);
  calibration_loaded_ = calibration_loaded_ || saved;
  finish_calibration(code, saved ? Result::Ok : Result::StorageError);
}

void FlightComputer::finish_calibration(CommandCode code, Result r) noexcept {
  supervisor_.end_calibration();
  last_result_ = r;
  send_ack(code, static_cast<std::uint8_t>(r));
}

void FlightComputer::send_ack(CommandCode code, std::uint8_t result) noexcept {
  Ack a;
  a.command = static_cast<std::uint8_t>(code);
  a.result = result;
  const std::uint32_t rejected = reader_.stats().rejected_total();
  a.rejected = static_cast<std::uint16_t>(rejected > 0xFFFFu ? 0xFFFFu : rejected);
  std::uint8_t frame[kAckFrameSize];
  ports_.link.write(frame, encode_ack(a, frame));
}

}  // namespace fw
