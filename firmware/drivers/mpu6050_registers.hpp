// drivers/mpu6050_registers.hpp — the MPU-6000/6050 registers the driver touches.
//
// From InvenSense "MPU-6000 and MPU-6050 Register Map and Descriptions" RM-MPU-6000A-00 rev 4.2
// and the product specification PS-MPU-6000A-00 rev 3.4 (sensitivities).
#ifndef FW_DRIVERS_MPU6050_REGISTERS_HPP
#define FW_DRIVERS_MPU6050_REGISTERS_HPP

#include <cstdint>

namespace fw::mpu6050 {

constexpr std::uint8_t kAddressAd0Low = 0x68;  // AD0 pin low; 0x69 when high
constexpr std::uint8_t kAddressAd0High = 0x69;

constexpr std::uint8_t kSmplrtDiv = 0x19;    // sample rate = gyro output rate / (1 + div)
constexpr std::uint8_t kConfig = 0x1A;       // EXT_SYNC_SET[5:3], DLPF_CFG[2:0]
constexpr std::uint8_t kGyroConfig = 0x1B;   // FS_SEL[4:3]
constexpr std::uint8_t kAccelConfig = 0x1C;  // AFS_SEL[4:3]
constexpr std::uint8_t kAccelXoutH = 0x3B;   // 0x3B..0x48: accel xyz, temp, gyro xyz (big-endian)
constexpr std::uint8_t kPwrMgmt1 = 0x6B;     // DEVICE_RESET[7], SLEEP[6], CLKSEL[2:0]
constexpr std::uint8_t kWhoAmI = 0x75;       // reads 0x68 whatever AD0 is

constexpr std::uint8_t kWhoAmIValue = 0x68;
constexpr std::uint8_t kDeviceReset = 0x80;
constexpr std::uint8_t kSleep = 0x40;
constexpr std::uint8_t kClockPllGyroX = 0x01;  // recommended over the internal 8 MHz oscillator
constexpr std::size_t kBurstSize = 14;         // 0x3B..0x48

/// Gyro sensitivity in LSB per °/s for FS_SEL 0..3 (±250, ±500, ±1000, ±2000 °/s).
constexpr float kGyroLsbPerDps[4] = {131.0f, 65.5f, 32.8f, 16.4f};
/// Accelerometer sensitivity in LSB per g for AFS_SEL 0..3 (±2, ±4, ±8, ±16 g).
constexpr float kAccelLsbPerG[4] = {16384.0f, 8192.0f, 4096.0f, 2048.0f};
/// Temperature: °C = raw / 340 + 36.53.
constexpr float kTempLsbPerC = 340.0f;
constexpr float kTempOffsetC = 36.53f;

}  // namespace fw::mpu6050

#endif  // FW_DRIVERS_MPU6050_REGISTERS_HPP
