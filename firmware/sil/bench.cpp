#include "bench.hpp"

#include "core/models/tsk2_model.hpp"
#include "link/command.hpp"
#include "sim/calibration.hpp"
#include "sim/units.hpp"

namespace fw::sil {

Bench::Bench(const ::sim::SimConfig& config, const WorldStart& start, ByteSink& link,
             const FlightConfig& firmware)
    : world_(config, start),
      imu_(world_.mpu(), delay_),
      esc1_(world_.pwm(0)),
      esc2_(world_.pwm(1)),
      firmware_(firmware),
      link_(link) {
  fc_.emplace(Ports{imu_, esc1_, esc2_, storage_, link_, world_.clock()});
  world_.set_mounting(firmware.mounting);
}

void Bench::reset() noexcept {
  stalled_ = 0;  // a reset ends whatever hung the loop
  fc_.emplace(Ports{imu_, esc1_, esc2_, storage_, link_, world_.clock()});
  if (profile_) fc_->begin(firmware_, *profile_, engines_);
}

bool Bench::begin(const FirmwareProfile& profile) noexcept {
  profile_ = profile;
  engines_ = build_engines(profile);
  return fc_->begin(firmware_, profile, engines_);
}

bool Bench::begin(const TskModel& model) noexcept {
  return begin(FirmwareProfile{&model, &kTsk2Model, nullptr, 0});
}

bool Bench::cycle() {
  world_.sample_sensor();
  last_.t_s = world_.time_s();
  last_.theta_deg = ::sim::rad_to_deg(world_.state().theta_rad);
  last_.rate_deg_s = ::sim::rad_to_deg(world_.state().rate_rad_s);
  for (int i = 0; i < 2; ++i) last_.speed_rad_s[i] = world_.state().speed_rad_s[i];
  bool ran = true;  // a stall is injected, not a scheduler bug
  if (stalled_ > 0) {
    --stalled_;
  } else {
    ran = fc_->poll();
  }
  last_.telemetry = fc_->last_telemetry();
  world_.advance_period();
  if (fc_->watchdog().expired(world_.clock().now_us())) {
    ++watchdog_resets_;
    reset();
  }
  return ran;
}

Result Bench::calibrate() {
  // A stalled loop never finishes a calibration: give up after twice the samples it needs.
  const std::uint32_t most =
      2 * (firmware_.calibration.level_samples + firmware_.calibration.gyro_samples);
  for (const char* command : {"cal gyro", "cal level"}) {
    Result r = Result::Moved;
    for (int attempt = 0; attempt < ::sim::kCalibrationAttempts && r == Result::Moved; ++attempt) {
      send(command);
      for (std::uint32_t n = 0; fc_->state() == State::Calibrating && n < most; ++n) cycle();
      r = fc_->state() == State::Calibrating ? Result::Busy : fc_->last_result();
    }
    if (r != Result::Ok) return r;
  }
  return Result::Ok;
}

bool Bench::send(const char* body) noexcept {
  char line[kMaxLine + 8];
  const std::size_t n = frame_command(body, line, sizeof line);
  feed(reinterpret_cast<const std::uint8_t*>(line), n);
  return n > 0;
}

void Bench::feed(const std::uint8_t* data, std::size_t size) noexcept {
  for (std::size_t i = 0; i < size; ++i) fc_->on_byte(data[i]);
}

}  // namespace fw::sil
