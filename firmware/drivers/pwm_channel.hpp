// drivers/pwm_channel.hpp — one servo-style PWM output (an ESC input).
//
// Implemented with LEDC on the ESP32 and by a recording fake / the simulated ESC on the host.
#ifndef FW_DRIVERS_PWM_CHANNEL_HPP
#define FW_DRIVERS_PWM_CHANNEL_HPP

#include <cstdint>

namespace fw {

class PwmChannel {
 public:
  /// Sets the frame rate (50 Hz for classic ESCs); false if the hardware cannot.
  virtual bool configure(std::uint32_t frame_hz) noexcept = 0;
  /// High time of every following frame, in microseconds.
  virtual void write_pulse_us(std::uint16_t pulse_us) noexcept = 0;

 protected:
  ~PwmChannel() = default;
};

}  // namespace fw

#endif  // FW_DRIVERS_PWM_CHANNEL_HPP
