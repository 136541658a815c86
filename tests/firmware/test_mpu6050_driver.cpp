// MPU6050 driver against the register map (RM-MPU-6000A-00 rev 4.2) and the product
// specification's sensitivities (PS-MPU-6000A-00 rev 3.4), through the simulated register file.
#include <gtest/gtest.h>

#include <vector>

#include "drivers/mpu6050.hpp"
#include "sim_hw/fakes.hpp"
#include "sim_hw/mpu6050_model.hpp"

namespace fw {
namespace {

using sim::RegisterWrite;

struct DriverRig {
  sim::Mpu6050Model mpu;
  sim::NoDelay delay;
  Mpu6050 imu{mpu, delay};
};

constexpr float kRadPerDeg = 3.14159265358979f / 180.0f;
constexpr float kG = 9.80665f;

TEST(Mpu6050Driver, BeginWritesTheDatasheetSequence) {
  DriverRig r;
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  const std::vector<RegisterWrite> expected = {
      {0x6B, 0x80},  // PWR_MGMT_1: DEVICE_RESET
      {0x6B, 0x01},  // PWR_MGMT_1: SLEEP = 0, CLKSEL = 1 (PLL, X gyro)
      {0x19, 0x04},  // SMPLRT_DIV: 1 kHz / (1 + 4) = 200 Hz
      {0x1A, 0x03},  // CONFIG: DLPF_CFG = 3 (gyro 42 Hz, 4.8 ms)
      {0x1B, 0x08},  // GYRO_CONFIG: FS_SEL = 1 (±500 °/s)
      {0x1C, 0x10},  // ACCEL_CONFIG: AFS_SEL = 2 (±8 g)
  };
  EXPECT_EQ(r.mpu.writes(), expected);
  EXPECT_GE(r.delay.total_ms(), 100u);  // reset needs 100 ms before the next write
  EXPECT_FALSE(r.mpu.asleep());
  EXPECT_EQ(r.mpu.reg(0x1A), 0x03);
  EXPECT_TRUE(r.imu.ready());
}

TEST(Mpu6050Driver, ChecksWhoAmIBeforeWritingAnything) {
  DriverRig r;
  r.mpu.set_who_am_i(0x70);  // an MPU6500 or a clone answering differently
  EXPECT_EQ(r.imu.begin(), Mpu6050Error::WrongDevice);
  EXPECT_TRUE(r.mpu.writes().empty());
  EXPECT_FALSE(r.imu.ready());
}

TEST(Mpu6050Driver, ReportsBusErrorsAndBadReadBack) {
  DriverRig a;
  a.mpu.fail_next(1);
  EXPECT_EQ(a.imu.begin(), Mpu6050Error::Bus);

  DriverRig b;
  b.mpu.ignore_config_writes(true);  // writes "succeed" but do not stick
  EXPECT_EQ(b.imu.begin(), Mpu6050Error::Verify);
  EXPECT_FALSE(b.imu.ready());

  DriverRig c;
  Mpu6050Config wrong_address;
  wrong_address.address = 0x69;  // AD0 high, nobody there
  EXPECT_EQ(c.imu.begin(wrong_address), Mpu6050Error::Bus);
}

TEST(Mpu6050Driver, RefusesOutOfRangeConfiguration) {
  DriverRig r;
  Mpu6050Config c;
  c.dlpf_cfg = 7;  // reserved
  EXPECT_EQ(r.imu.begin(c), Mpu6050Error::BadConfig);
  c = {};
  c.gyro_fs_sel = 4;
  EXPECT_EQ(r.imu.begin(c), Mpu6050Error::BadConfig);
  c = {};
  c.accel_afs_sel = 4;
  EXPECT_EQ(r.imu.begin(c), Mpu6050Error::BadConfig);
}

TEST(Mpu6050Driver, ScalesWithTheDatasheetSensitivities) {
  DriverRig r;
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  // Raw words typed in directly (big-endian, from ACCEL_XOUT_H 0x3B).
  r.mpu.set_raw(0, 4096);   // +1 g at AFS_SEL 2
  r.mpu.set_raw(1, -2048);  // -0.5 g
  r.mpu.set_raw(2, 8192);   // +2 g
  r.mpu.set_raw(3, 0);      // 36.53 °C
  r.mpu.set_raw(4, 655);    // 10 °/s at 65.5 LSB/(°/s)
  r.mpu.set_raw(5, -131);   // -2 °/s
  r.mpu.set_raw(6, 32767);  // full scale: 500.26 °/s
  ImuSample s;
  ASSERT_TRUE(r.imu.read(s));
  EXPECT_FLOAT_EQ(s.accel_m_s2[0], 1.0f * kG);
  EXPECT_FLOAT_EQ(s.accel_m_s2[1], -0.5f * kG);
  EXPECT_FLOAT_EQ(s.accel_m_s2[2], 2.0f * kG);
  EXPECT_FLOAT_EQ(s.temp_c, 36.53f);
  EXPECT_NEAR(s.gyro_rad_s[0], 10.0f * kRadPerDeg, 1e-6f);
  EXPECT_NEAR(s.gyro_rad_s[1], -2.0f * kRadPerDeg, 1e-6f);
  EXPECT_NEAR(s.gyro_rad_s[2], 32767.0f / 65.5f * kRadPerDeg, 1e-4f);
  EXPECT_EQ(s.raw[6], 32767);
  EXPECT_EQ(r.mpu.reads(), 3u);  // WHO_AM_I, config read-back, one 14-byte burst
}

TEST(Mpu6050Driver, EveryRangeUsesItsSensitivity) {
  const float gyro_lsb[4] = {131.0f, 65.5f, 32.8f, 16.4f};
  const float accel_lsb[4] = {16384.0f, 8192.0f, 4096.0f, 2048.0f};
  for (std::uint8_t fs = 0; fs < 4; ++fs) {
    DriverRig r;
    Mpu6050Config c;
    c.gyro_fs_sel = fs;
    c.accel_afs_sel = fs;
    ASSERT_EQ(r.imu.begin(c), Mpu6050Error::Ok);
    EXPECT_EQ(r.mpu.reg(0x1B), fs << 3);
    EXPECT_EQ(r.mpu.reg(0x1C), fs << 3);
    EXPECT_FLOAT_EQ(r.imu.gyro_rad_s_per_lsb(), kRadPerDeg / gyro_lsb[fs]);
    EXPECT_FLOAT_EQ(r.imu.accel_m_s2_per_lsb(), kG / accel_lsb[fs]);
  }
}

TEST(Mpu6050Driver, ModelAndDriverAgreeOnPhysicalValues) {
  DriverRig r;
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  const double gyro[3] = {-12.5, 47.0, 0.25};
  const double accel[3] = {-0.17364817766, 0.0, 0.98480775301};  // 10° pitch
  r.mpu.set_motion(gyro, accel, 30.0);
  ImuSample s;
  ASSERT_TRUE(r.imu.read(s));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.gyro_rad_s[i], static_cast<float>(gyro[i]) * kRadPerDeg,
                0.5f / 65.5f * kRadPerDeg);
    EXPECT_NEAR(s.accel_m_s2[i], static_cast<float>(accel[i]) * kG, 0.5f / 4096.0f * kG);
  }
  EXPECT_NEAR(s.temp_c, 30.0f, 0.01f);
}

TEST(Mpu6050Driver, SubtractsTheGyroBias) {
  DriverRig r;
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  r.mpu.set_raw(5, 131);  // 2 °/s of zero-rate offset
  const float bias[3] = {0.0f, 2.0f * kRadPerDeg, 0.0f};
  r.imu.set_gyro_bias(bias);
  ImuSample s;
  ASSERT_TRUE(r.imu.read(s));
  EXPECT_NEAR(s.gyro_rad_s[1], 0.0f, 1e-6f);
}

TEST(Mpu6050Driver, ReadFailsCleanlyOnBusErrorOrBeforeBegin) {
  DriverRig r;
  ImuSample s;
  s.raw[0] = 77;
  EXPECT_FALSE(r.imu.read(s));  // not begun
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  r.mpu.fail_next(1);
  EXPECT_FALSE(r.imu.read(s));
  EXPECT_EQ(s.raw[0], 77);  // untouched
  EXPECT_TRUE(r.imu.read(s));
}

TEST(Mpu6050Driver, ModelSaturatesLikeTheAdc) {
  DriverRig r;
  ASSERT_EQ(r.imu.begin(), Mpu6050Error::Ok);
  const double gyro[3] = {900.0, -900.0, 0.0};  // beyond ±500 °/s
  const double accel[3] = {0.0, 0.0, 1.0};
  r.mpu.set_motion(gyro, accel);
  ImuSample s;
  ASSERT_TRUE(r.imu.read(s));
  EXPECT_EQ(s.raw[4], 32767);
  EXPECT_EQ(s.raw[5], -32768);
}

}  // namespace
}  // namespace fw
