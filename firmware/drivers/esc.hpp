// drivers/esc.hpp — an ESC behind a PWM channel, with hard pulse limits.
//
// Whatever the caller asks, the channel only ever sees pulses in [min_us, max_us] (rounded to
// 1 µs; NaN goes to idle). idle() writes the arming/stop pulse (1000 µs), below every ESC's
// start threshold. The limits are the last line of defence under the pulse map's own clamp.
#ifndef FW_DRIVERS_ESC_HPP
#define FW_DRIVERS_ESC_HPP

#include <cstdint>

#include "drivers/pwm_channel.hpp"

namespace fw {

struct EscLimits {
  std::uint16_t idle_us = 1000;  // motor stopped (also the calibration's low end)
  std::uint16_t min_us = 1000;
  std::uint16_t max_us = 2000;  // full throttle (the calibration's high end)
  std::uint32_t frame_hz = 50;
};

class Esc {
 public:
  explicit Esc(PwmChannel& channel) noexcept : channel_(channel) {}

  /// Validates the limits, sets the frame rate and outputs idle. False leaves the ESC unusable.
  bool begin(const EscLimits& limits = {}) noexcept;
  bool ready() const noexcept { return ready_; }
  const EscLimits& limits() const noexcept { return limits_; }

  void idle() noexcept { write_us(static_cast<float>(limits_.idle_us)); }
  /// Clamped, rounded, then written; returns the pulse actually written.
  std::uint16_t write_us(float pulse_us) noexcept;
  std::uint16_t last_us() const noexcept { return last_us_; }
  bool at_idle() const noexcept { return last_us_ == limits_.idle_us; }

 private:
  PwmChannel& channel_;
  EscLimits limits_{};
  std::uint16_t last_us_ = 0;
  bool ready_ = false;
};

}  // namespace fw

#endif  // FW_DRIVERS_ESC_HPP
