// drivers/i2c_bus.hpp — the register-level I²C access the MPU6050 driver needs.
//
// Implemented by Wire on the ESP32 and by a simulated MPU6050 register file on the host.
// Both calls return false on any bus error (NAK, timeout, short read); the driver never
// retries on its own, the loop's failsafe decides.
#ifndef FW_DRIVERS_I2C_BUS_HPP
#define FW_DRIVERS_I2C_BUS_HPP

#include <cstddef>
#include <cstdint>

namespace fw {

class I2cBus {
 public:
  /// Writes one register: START addr+W reg value STOP.
  virtual bool write_register(std::uint8_t address, std::uint8_t reg,
                              std::uint8_t value) noexcept = 0;
  /// Burst-reads `size` registers from `reg` on: START addr+W reg RESTART addr+R data... STOP.
  virtual bool read_registers(std::uint8_t address, std::uint8_t reg, std::uint8_t* data,
                              std::size_t size) noexcept = 0;

 protected:
  ~I2cBus() = default;
};

/// Blocking delay, used only at start-up (device reset), never in the control cycle.
class Delay {
 public:
  virtual void delay_ms(std::uint32_t ms) noexcept = 0;

 protected:
  ~Delay() = default;
};

}  // namespace fw

#endif  // FW_DRIVERS_I2C_BUS_HPP
