// core/imu_monitor.hpp — is this IMU sample believable?
//
// An MPU6050 that lost the bus, browned out or got reset by motor noise often keeps answering
// with frozen registers, all zeros or saturated words instead of failing the transfer
// (docs/plant.md §7.3: "MPU6050 reading 0.0 next to PWM wiring"). The monitor flags: a failed
// read, non-finite scaled values, |a| outside a band around 1 g (all-zero reads land here), a
// saturated gyro word, and the same seven raw words for `stuck_cycles` samples in a row
// (a live sensor's noise changes at least one LSB every sample).
#ifndef FW_CORE_IMU_MONITOR_HPP
#define FW_CORE_IMU_MONITOR_HPP

#include <cstdint>

#include "drivers/imu_sample.hpp"

namespace fw {

enum class ImuHealth : std::uint8_t {
  Ok = 0,
  ReadError,
  NonFinite,
  AccelOutOfBand,
  Saturated,
  Stuck
};

class ImuMonitor {
 public:
  void configure(std::uint32_t stuck_cycles, float accel_min_g, float accel_max_g) noexcept;
  void reset() noexcept {
    repeats_ = 0;
    have_last_ = false;
  }

  /// Judges one read: `read_ok` is the driver's bus result, `s` its sample.
  ImuHealth check(bool read_ok, const ImuSample& s) noexcept;

 private:
  std::uint32_t stuck_cycles_ = 10;
  float min_sq_ = 0.0f, max_sq_ = 0.0f;  // |a|² band in (m/s²)²
  std::int16_t last_[7] = {};
  std::uint32_t repeats_ = 0;
  bool have_last_ = false;
};

}  // namespace fw

#endif  // FW_CORE_IMU_MONITOR_HPP
