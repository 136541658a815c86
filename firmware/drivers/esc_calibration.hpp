// drivers/esc_calibration.hpp — throttle-range calibration of both ESCs, non-blocking.
//
// The classic procedure (BLHeli, SimonK, most 30 A ESCs): with the props OFF, output full
// throttle, power the ESCs, wait for their beeps (they learn the top end), output the low end,
// wait for the confirmation beeps. Running it by accident with props on is dangerous, so
// start() needs the literal confirmation token and the caller must be disarmed; the routine
// is advanced by the loop every cycle (tick()) and abort() drops both outputs to idle at once.
#ifndef FW_DRIVERS_ESC_CALIBRATION_HPP
#define FW_DRIVERS_ESC_CALIBRATION_HPP

#include <cstdint>

#include "drivers/esc.hpp"

namespace fw {

constexpr const char* kEscCalibrationToken = "CONFIRM";

class EscCalibration {
 public:
  enum class Phase : std::uint8_t { Idle, High, Low, Done };

  EscCalibration(Esc& a, Esc& b) noexcept : esc_{&a, &b} {}

  /// Durations of the two phases (the user powers the ESCs during the high phase).
  void set_durations_ms(std::uint32_t high_ms, std::uint32_t low_ms) noexcept {
    high_ms_ = high_ms;
    low_ms_ = low_ms;
  }

  /// Starts only with token == kEscCalibrationToken; returns whether it started.
  bool start(const char* token, std::uint32_t now_ms) noexcept;
  /// Advances the routine and writes the pulses; returns the phase after this tick.
  Phase tick(std::uint32_t now_ms) noexcept;
  void abort() noexcept;

  Phase phase() const noexcept { return phase_; }
  bool active() const noexcept { return phase_ == Phase::High || phase_ == Phase::Low; }

 private:
  void write_both(std::uint16_t us) noexcept;

  Esc* esc_[2];
  Phase phase_ = Phase::Idle;
  std::uint32_t phase_start_ms_ = 0;
  std::uint32_t high_ms_ = 8000, low_ms_ = 4000;
};

}  // namespace fw

#endif  // FW_DRIVERS_ESC_CALIBRATION_HPP
