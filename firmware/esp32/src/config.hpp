// config.hpp — every pin and compile-time setting of the rig firmware, in one place.
//
// Run-time parameters (gains, limits, pulse map) are fw::Params, settable over the link with
// `set NAME VALUE`; their defaults are in firmware/core/params.hpp.
#ifndef FW_ESP32_CONFIG_HPP
#define FW_ESP32_CONFIG_HPP

#include <cstddef>
#include <cstdint>

#include "core/flight_computer.hpp"

namespace rig {

// ---- pins (ESP32 DevKit v1) ----------------------------------------------------------------
constexpr std::uint8_t kPinSda = 21;   // MPU6050 SDA
constexpr std::uint8_t kPinScl = 22;   // MPU6050 SCL
constexpr std::uint8_t kPinEsc1 = 25;  // ESC of rotor 1 (positive torque raises theta)
constexpr std::uint8_t kPinEsc2 = 26;  // ESC of rotor 2
constexpr std::uint8_t kPinLed = 2;    // on while armed

// ---- buses and link ------------------------------------------------------------------------
constexpr std::uint32_t kI2cHz = 400000;       // MPU6050 fast mode
constexpr std::uint16_t kI2cTimeoutMs = 2;     // a hung bus fails the read, not the loop
constexpr std::uint32_t kBaud = 115200;        // telemetry needs 1800 B/s of 11520
constexpr std::size_t kSerialTxBuffer = 1024;  // frames queue here instead of blocking
constexpr std::uint8_t kLedcChannelEsc1 = 0;   // Arduino-ESP32 2.x LEDC channels
constexpr std::uint8_t kLedcChannelEsc2 = 1;
constexpr std::uint8_t kLedcBits = 16;  // 65536 steps per 20 ms frame: 0.3 µs

// ---- watchdog ------------------------------------------------------------------------------
// The task watchdog resets the chip when no control cycle ran for this long (a stalled loop,
// a bus read that blocks despite kI2cTimeoutMs). ESP-IDF 4.4's API counts whole seconds; 1 s
// is its shortest. The rig then boots disarmed with the ESCs at idle.
constexpr std::uint32_t kWatchdogTimeoutS = 1;

// ---- loop, sensor, ESCs --------------------------------------------------------------------
inline fw::FlightConfig flight_config() {
  fw::FlightConfig c;
  c.period_us = 20000;       // Ts = 20 ms, as in the paper
  c.imu.address = 0x68;      // AD0 low
  c.imu.dlpf_cfg = 3;        // 42 Hz gyro / 44 Hz accel, ~4.8 ms delay
  c.imu.gyro_fs_sel = 1;     // ±500 °/s
  c.imu.accel_afs_sel = 2;   // ±8 g
  c.imu.smplrt_div = 4;      // 200 Hz register updates
  c.mounting.gyro_axis = 1;  // x along the bar towards rotor 1, z up (README: sign check)
  c.mounting.gyro_sign = -1.0f;
  c.mounting.along_axis = 0;
  c.mounting.along_sign = 1.0f;
  c.mounting.up_axis = 2;
  c.esc.idle_us = 1000;
  c.esc.min_us = 1000;
  c.esc.max_us = 2000;
  c.esc.frame_hz = 50;
  c.esc_cal_high_ms = 8000;  // time to plug the battery in and hear the high-end beeps
  c.esc_cal_low_ms = 4000;
  return c;
}

}  // namespace rig

#endif  // FW_ESP32_CONFIG_HPP
