#include "mpu6050.hpp"

#include "control/units.hpp"

namespace fw {

Mpu6050Error Mpu6050::begin(const Mpu6050Config& config) noexcept {
  ready_ = false;
  if (config.dlpf_cfg > 6 || config.gyro_fs_sel > 3 || config.accel_afs_sel > 3) {
    return Mpu6050Error::BadConfig;
  }
  config_ = config;
  const std::uint8_t a = config.address;
  std::uint8_t who = 0;
  if (!bus_.read_registers(a, mpu6050::kWhoAmI, &who, 1)) return Mpu6050Error::Bus;
  if (who != mpu6050::kWhoAmIValue) return Mpu6050Error::WrongDevice;

  // Reset to the power-on state (the ESP32 may reboot while the sensor stays powered), then
  // leave sleep with the PLL clock. The reset needs 100 ms (register map, PWR_MGMT_1).
  if (!bus_.write_register(a, mpu6050::kPwrMgmt1, mpu6050::kDeviceReset)) return Mpu6050Error::Bus;
  delay_.delay_ms(100);
  if (!bus_.write_register(a, mpu6050::kPwrMgmt1, mpu6050::kClockPllGyroX))
    return Mpu6050Error::Bus;

  const std::uint8_t want[4] = {config.smplrt_div,
                                config.dlpf_cfg,  // CONFIG: EXT_SYNC_SET = 0 (no frame sync)
                                static_cast<std::uint8_t>(config.gyro_fs_sel << 3),
                                static_cast<std::uint8_t>(config.accel_afs_sel << 3)};
  for (std::uint8_t i = 0; i < 4; ++i) {
    if (!bus_.write_register(a, static_cast<std::uint8_t>(mpu6050::kSmplrtDiv + i), want[i])) {
      return Mpu6050Error::Bus;
    }
  }
  std::uint8_t got[4] = {};
  if (!bus_.read_registers(a, mpu6050::kSmplrtDiv, got, 4)) return Mpu6050Error::Bus;
  for (int i = 0; i < 4; ++i) {
    if (got[i] != want[i]) return Mpu6050Error::Verify;
  }

  gyro_scale_ = control::deg_to_rad(1.0f) / mpu6050::kGyroLsbPerDps[config.gyro_fs_sel];
  accel_scale_ = control::kGravity_m_s2<float> / mpu6050::kAccelLsbPerG[config.accel_afs_sel];
  ready_ = true;
  return Mpu6050Error::Ok;
}

bool Mpu6050::read(ImuSample& out) noexcept {
  if (!ready_) return false;
  std::uint8_t b[mpu6050::kBurstSize];
  if (!bus_.read_registers(config_.address, mpu6050::kAccelXoutH, b, sizeof b)) return false;
  for (int i = 0; i < 7; ++i) {
    const auto word = static_cast<std::uint16_t>((b[2 * i] << 8) | b[2 * i + 1]);
    out.raw[i] = static_cast<std::int16_t>(word);
  }
  for (int i = 0; i < 3; ++i) {
    out.accel_m_s2[i] = static_cast<float>(out.raw[i]) * accel_scale_;
    out.gyro_rad_s[i] = static_cast<float>(out.raw[4 + i]) * gyro_scale_ - bias_[i];
  }
  out.temp_c = static_cast<float>(out.raw[3]) / mpu6050::kTempLsbPerC + mpu6050::kTempOffsetC;
  return true;
}

void Mpu6050::set_gyro_bias(const float bias_rad_s[3]) noexcept {
  for (int i = 0; i < 3; ++i) bias_[i] = bias_rad_s[i];
}

}  // namespace fw
