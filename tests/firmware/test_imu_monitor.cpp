// Plausibility of IMU samples, one rule per test.
#include <gtest/gtest.h>

#include <cmath>

#include "control/units.hpp"
#include "core/imu_monitor.hpp"

namespace fw {
namespace {

ImuSample level(std::int16_t dither = 0) {
  ImuSample s;
  s.accel_m_s2[2] = control::kGravity_m_s2<float>;
  s.raw[2] = static_cast<std::int16_t>(4096 + dither);
  return s;
}

ImuMonitor monitor() {
  ImuMonitor m;
  m.configure(10, 0.3f, 2.5f);
  return m;
}

TEST(ImuMonitor, AcceptsALiveLevelSensor) {
  ImuMonitor m = monitor();
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(m.check(true, level(static_cast<std::int16_t>(k % 3))), ImuHealth::Ok);
  }
}

TEST(ImuMonitor, FlagsAFailedRead) {
  ImuMonitor m = monitor();
  EXPECT_EQ(m.check(false, level()), ImuHealth::ReadError);
}

TEST(ImuMonitor, FlagsNonFiniteValues) {
  ImuMonitor m = monitor();
  ImuSample s = level();
  s.gyro_rad_s[1] = std::nanf("");
  EXPECT_EQ(m.check(true, s), ImuHealth::NonFinite);
  s = level();
  s.accel_m_s2[0] = INFINITY;
  EXPECT_EQ(m.check(true, s), ImuHealth::NonFinite);
}

TEST(ImuMonitor, FlagsAnAccelerationFarFromOneG) {
  ImuMonitor m = monitor();
  ImuSample zero;  // all registers 0
  EXPECT_EQ(m.check(true, zero), ImuHealth::AccelOutOfBand);
  ImuSample big = level();
  big.accel_m_s2[2] = 3.0f * control::kGravity_m_s2<float>;
  EXPECT_EQ(m.check(true, big), ImuHealth::AccelOutOfBand);
}

TEST(ImuMonitor, FlagsASaturatedGyro) {
  ImuMonitor m = monitor();
  ImuSample s = level();
  s.raw[6] = INT16_MIN;
  EXPECT_EQ(m.check(true, s), ImuHealth::Saturated);
}

TEST(ImuMonitor, FlagsTenIdenticalSamplesInARow) {
  ImuMonitor m = monitor();
  const ImuSample s = level(5);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(m.check(true, s), ImuHealth::Ok) << k;
  EXPECT_EQ(m.check(true, s), ImuHealth::Stuck);
  EXPECT_EQ(m.check(true, level(6)), ImuHealth::Ok);  // one changed LSB and it is alive again
}

TEST(ImuMonitor, AReadErrorRestartsTheStuckCount) {
  ImuMonitor m = monitor();
  const ImuSample s = level();
  for (int k = 0; k < 8; ++k) m.check(true, s);
  m.check(false, s);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(m.check(true, s), ImuHealth::Ok) << k;
}

}  // namespace
}  // namespace fw
