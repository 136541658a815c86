// core/ports.hpp — the small interfaces the portable loop needs from a platform.
//
// The ESP32 application implements them with micros()/Serial; host tests and the simulator
// implement them with a virtual clock and buffers. Destructors are protected and non-virtual:
// the loop never owns or deletes a port, and a virtual destructor would link operator delete
// (the heap) into the firmware.
#ifndef FW_CORE_PORTS_HPP
#define FW_CORE_PORTS_HPP

#include <cstddef>
#include <cstdint>

namespace fw {

/// Monotonic microseconds; wraps at 2^32 (all differences are taken modulo 2^32).
class Clock {
 public:
  virtual std::uint32_t micros() noexcept = 0;

 protected:
  ~Clock() = default;
};

/// Where telemetry and acknowledgement frames go (a UART, a pseudo-terminal, a buffer).
class ByteSink {
 public:
  virtual void write(const std::uint8_t* data, std::size_t size) noexcept = 0;

 protected:
  ~ByteSink() = default;
};

}  // namespace fw

#endif  // FW_CORE_PORTS_HPP
