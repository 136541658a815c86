// sim_hw/mpu6050_model.hpp — a simulated MPU6050 at register level, behind fw::I2cBus.
//
// Host only (tests now, software-in-the-loop later). It keeps the register file the driver
// talks to: reset values (PWR_MGMT_1 = 0x40 asleep, WHO_AM_I = 0x68), DEVICE_RESET, the
// configuration registers, and the 14 data registers, which set_motion() fills from physical
// rates and specific forces using the full-scale range currently programmed (with rounding and
// 16-bit saturation, like the ADC). Every write is logged for register-sequence tests, and
// faults can be injected: NAKs, a frozen register file, a different WHO_AM_I, raw overrides.
// Its sensitivities are typed in from the datasheet here, independently of the driver's table.
#ifndef FW_SIM_HW_MPU6050_MODEL_HPP
#define FW_SIM_HW_MPU6050_MODEL_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "drivers/i2c_bus.hpp"

namespace fw::sim {

struct RegisterWrite {
  std::uint8_t reg;
  std::uint8_t value;
  bool operator==(const RegisterWrite& o) const { return reg == o.reg && value == o.value; }
};

class Mpu6050Model final : public I2cBus {
 public:
  explicit Mpu6050Model(std::uint8_t address = 0x68);

  bool write_register(std::uint8_t address, std::uint8_t reg, std::uint8_t value) noexcept override;
  bool read_registers(std::uint8_t address, std::uint8_t reg, std::uint8_t* data,
                      std::size_t size) noexcept override;

  /// Physical input: body rates in °/s and specific force in g (what the sensor measures at
  /// rest is +1 g on the up axis). Ignored while asleep or frozen.
  void set_motion(const double (&gyro_dps)[3], const double (&accel_g)[3], double temp_c = 25.0);
  /// Overwrites one raw data word (0 ax .. 3 temp .. 6 gz) — for implausible-data tests.
  void set_raw(int index, std::int16_t value);

  // ---- fault injection ------------------------------------------------------------------------
  void fail_next(int transfers) { fail_next_ = transfers; }  // NAK the next n transfers
  void fail_always(bool on) { fail_always_ = on; }
  void freeze(bool on) { frozen_ = on; }  // data registers stop updating (a hung sensor)
  /// Runs before every register read: a test makes the read block (advance its clock).
  void on_read(std::function<void()> hook) { on_read_ = std::move(hook); }
  void set_who_am_i(std::uint8_t v) {
    who_am_i_ = v;
    regs_[0x75] = v;
  }
  void ignore_config_writes(bool on) { ignore_config_ = on; }  // for read-back verification

  // ---- inspection -----------------------------------------------------------------------------
  std::uint8_t reg(std::uint8_t r) const { return regs_[r]; }
  bool asleep() const { return (regs_[0x6B] & 0x40) != 0; }
  const std::vector<RegisterWrite>& writes() const { return writes_; }
  void clear_log() { writes_.clear(); }
  std::size_t reads() const { return reads_; }
  std::size_t resets() const { return resets_; }

 private:
  void power_on_reset();
  bool transfer_fails();

  std::uint8_t address_;
  std::uint8_t regs_[128] = {};
  std::uint8_t who_am_i_ = 0x68;
  std::vector<RegisterWrite> writes_;
  std::size_t reads_ = 0, resets_ = 0;
  int fail_next_ = 0;
  bool fail_always_ = false, frozen_ = false, ignore_config_ = false;
  std::function<void()> on_read_;
};

}  // namespace fw::sim

#endif  // FW_SIM_HW_MPU6050_MODEL_HPP
