// drivers/mpu6050.hpp — MPU6050 at register level over an abstract I²C bus.
//
// begin(): check WHO_AM_I, reset, wake on the gyro PLL, program SMPLRT_DIV, CONFIG (DLPF),
// GYRO_CONFIG and ACCEL_CONFIG, then read those four back (a bus that "succeeds" but talks to
// nothing shows up here). read(): one 14-byte burst from ACCEL_XOUT_H, scaled to SI with the
// datasheet sensitivities, gyro bias removed. Defaults are the bench's: DLPF_CFG 3 (42 Hz gyro,
// 4.8 ms delay), ±500 °/s (65.5 LSB/(°/s)), ±8 g (4096 LSB/g), 1 kHz / (1 + 4) = 200 Hz.
#ifndef FW_DRIVERS_MPU6050_HPP
#define FW_DRIVERS_MPU6050_HPP

#include <cstdint>

#include "drivers/i2c_bus.hpp"
#include "drivers/imu_sample.hpp"
#include "drivers/mpu6050_registers.hpp"

namespace fw {

struct Mpu6050Config {
  std::uint8_t address = mpu6050::kAddressAd0Low;
  std::uint8_t dlpf_cfg = 3;       // 0..6
  std::uint8_t gyro_fs_sel = 1;    // 0..3
  std::uint8_t accel_afs_sel = 2;  // 0..3
  std::uint8_t smplrt_div = 4;
};

enum class Mpu6050Error : std::uint8_t {
  Ok = 0,
  BadConfig,    // a field outside its register's range
  Bus,          // a transfer failed
  WrongDevice,  // WHO_AM_I is not 0x68
  Verify,       // configuration registers read back different
};

class Mpu6050 {
 public:
  Mpu6050(I2cBus& bus, Delay& delay) noexcept : bus_(bus), delay_(delay) {}

  Mpu6050Error begin(const Mpu6050Config& config = {}) noexcept;
  bool ready() const noexcept { return ready_; }
  const Mpu6050Config& config() const noexcept { return config_; }

  /// One burst read; false (sample untouched) on a bus error or before begin().
  bool read(ImuSample& out) noexcept;

  /// Scale factors of the configured ranges (SI per LSB).
  float gyro_rad_s_per_lsb() const noexcept { return gyro_scale_; }
  float accel_m_s2_per_lsb() const noexcept { return accel_scale_; }

  void set_gyro_bias(const float bias_rad_s[3]) noexcept;
  const float* gyro_bias() const noexcept { return bias_; }

 private:
  I2cBus& bus_;
  Delay& delay_;
  Mpu6050Config config_{};
  float gyro_scale_ = 0.0f, accel_scale_ = 0.0f;
  float bias_[3] = {0.0f, 0.0f, 0.0f};
  bool ready_ = false;
};

}  // namespace fw

#endif  // FW_DRIVERS_MPU6050_HPP
