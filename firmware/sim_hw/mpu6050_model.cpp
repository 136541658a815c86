#include "mpu6050_model.hpp"

#include <cmath>

namespace fw::sim {
namespace {

// PS-MPU-6000A-00 rev 3.4, tables 6.1/6.2: LSB/(°/s) for FS_SEL 0..3, LSB/g for AFS_SEL 0..3.
constexpr double kGyroSensitivity[4] = {131.0, 65.5, 32.8, 16.4};
constexpr double kAccelSensitivity[4] = {16384.0, 8192.0, 4096.0, 2048.0};

std::int16_t adc(double lsb) {
  const double r = std::round(lsb);
  if (r >= 32767.0) return 32767;
  if (r <= -32768.0) return -32768;
  return static_cast<std::int16_t>(r);
}

}  // namespace

Mpu6050Model::Mpu6050Model(std::uint8_t address) : address_(address) { power_on_reset(); }

void Mpu6050Model::power_on_reset() {
  for (auto& r : regs_) r = 0;
  regs_[0x6B] = 0x40;  // SLEEP
  regs_[0x75] = who_am_i_;
  ++resets_;
}

bool Mpu6050Model::transfer_fails() {
  if (fail_always_) return true;
  if (fail_next_ > 0) {
    --fail_next_;
    return true;
  }
  return false;
}

bool Mpu6050Model::write_register(std::uint8_t address, std::uint8_t reg,
                                  std::uint8_t value) noexcept {
  if (address != address_ || transfer_fails()) return false;
  writes_.push_back({reg, value});
  if (reg >= 0x80) return false;
  if (reg == 0x6B && (value & 0x80) != 0) {  // DEVICE_RESET, self-clearing
    power_on_reset();
    return true;
  }
  if ((reg >= 0x3B && reg <= 0x48) || reg == 0x75) return true;  // read-only: ignored
  if (ignore_config_ && reg >= 0x19 && reg <= 0x1C) return true;
  regs_[reg] = value;
  return true;
}

bool Mpu6050Model::read_registers(std::uint8_t address, std::uint8_t reg, std::uint8_t* data,
                                  std::size_t size) noexcept {
  if (on_read_) on_read_();
  if (address != address_ || transfer_fails()) return false;
  if (reg + size > sizeof regs_) return false;
  ++reads_;
  for (std::size_t i = 0; i < size; ++i) data[i] = regs_[reg + i];
  return true;
}

void Mpu6050Model::set_motion(const double (&gyro_dps)[3], const double (&accel_g)[3],
                              double temp_c) {
  if (asleep() || frozen_) return;
  const double gs = kGyroSensitivity[(regs_[0x1B] >> 3) & 3];
  const double as = kAccelSensitivity[(regs_[0x1C] >> 3) & 3];
  for (int i = 0; i < 3; ++i) {
    set_raw(i, adc(accel_g[i] * as));
    set_raw(4 + i, adc(gyro_dps[i] * gs));
  }
  set_raw(3, adc((temp_c - 36.53) * 340.0));
}

void Mpu6050Model::set_raw(int index, std::int16_t value) {
  const auto u = static_cast<std::uint16_t>(value);
  regs_[0x3B + 2 * index] = static_cast<std::uint8_t>(u >> 8);
  regs_[0x3B + 2 * index + 1] = static_cast<std::uint8_t>(u & 0xFF);
}

}  // namespace fw::sim
