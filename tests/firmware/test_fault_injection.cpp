// Faults injected into the whole firmware on the host, each with its failsafe asserted: a NaN
// IMU sample while armed, a non-finite estimate from finite samples, a stalled loop and a bus
// read that blocks (both caught by the watchdog, which resets the processor), and a reset
// (brown-out) while armed: the rig always comes back disarmed with the motors at idle.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <optional>

#include "core/control_cycle.hpp"
#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

TEST(FaultInjection, NanImuSampleWhileArmedCutsTheMotorsInThatCycle) {
  Rig r;
  ASSERT_TRUE(r.fly_level());
  const float nan_bias[3] = {0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
  r.imu.set_gyro_bias(nan_bias);  // every sample's pitch rate is NaN from now on
  r.cycle();
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), Fault::ImuImplausible);
  EXPECT_TRUE(r.motors_idle());
  EXPECT_EQ(r.telemetry.back().pulse1_us, 1000);
  EXPECT_TRUE(std::isfinite(r.telemetry.back().theta_deg));  // NaN never reached the estimate
  EXPECT_TRUE(std::isfinite(r.telemetry.back().u1_pct));
}

// Finite, extreme inputs can overflow the filter's sum; the update is refused, the estimate
// keeps its last finite value and the filter restarts from the next accelerometer angle.
TEST(FaultInjection, FiniteSamplesThatWouldMakeTheEstimateNonFiniteAreRefused) {
  ControlCycle c;
  ImuSample s{};
  s.accel_m_s2[2] = 9.81f;  // level
  // A finite (absurd) level offset puts the estimate at half the float range, on the side
  // the gyro's rate then pushes it beyond.
  const float sign = ImuMounting{}.gyro_sign;
  c.set_level_offset_rad(-sign * FLT_MAX / 2);
  CycleOutput o = c.run(s, 0.02f);
  ASSERT_TRUE(o.estimate_valid);
  EXPECT_FLOAT_EQ(o.theta_rad, sign * FLT_MAX / 2);
  s.gyro_rad_s[0] = s.gyro_rad_s[1] = s.gyro_rad_s[2] = FLT_MAX;
  o = c.run(s, 1.0f);  // theta + rate dt overflows
  EXPECT_FALSE(o.estimate_valid);
  EXPECT_TRUE(std::isfinite(o.theta_rad));
  EXPECT_FLOAT_EQ(o.theta_rad, sign * FLT_MAX / 2);  // the last finite estimate
  EXPECT_TRUE(std::isfinite(o.command.duty_pct[0]));
  EXPECT_TRUE(std::isfinite(o.command.duty_pct[1]));
  c.set_level_offset_rad(0.0f);
  s.gyro_rad_s[0] = s.gyro_rad_s[1] = s.gyro_rad_s[2] = 0.0f;
  o = c.run(s, 0.02f);  // restarted at the accelerometer angle
  EXPECT_TRUE(o.estimate_valid);
  EXPECT_FLOAT_EQ(o.theta_rad, 0.0f);
}

// In the whole firmware the same overflow trips the estimate failsafe while armed: the level
// offset is set behind the firmware's back (a corrupted RAM word), since `cal level` refuses
// anything but a measured, bounded offset.
TEST(FaultInjection, NonFiniteEstimateWhileArmedCutsTheMotors) {
  Rig r;
  ASSERT_TRUE(r.fly_level());
  const_cast<ControlCycle&>(r.fc.cycle()).set_level_offset_rad(-FLT_MAX);
  r.cycle();
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), Fault::Estimate);
  EXPECT_TRUE(r.motors_idle());
  EXPECT_EQ(r.telemetry.back().pulse1_us, 1000);
  EXPECT_EQ(r.telemetry.back().pulse2_us, 1000);
}

// A processor reset: a new FlightComputer on the same hardware (ESC outputs, storage), begun
// again, as after a brown-out or a watchdog reset.
void reset(Rig& r, std::optional<FlightComputer>& fc) {
  fc.emplace(Ports{r.imu, r.esc1, r.esc2, r.storage, r.sink, r.clock});
  ASSERT_TRUE(fc->begin(r.config, kDefaultProfile, kDefaultEngines));
}

TEST(FaultInjection, ResetWhileArmedComesBackDisarmedAtIdle) {
  Rig r;
  ASSERT_TRUE(r.fly_level());
  std::optional<FlightComputer> after;
  reset(r, after);
  EXPECT_EQ(after->state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());  // begin() writes idle before anything else
  for (int k = 0; k < 50; ++k) {
    r.write_pose();
    after->run_cycle();
    r.clock.advance_us(r.config.period_us);
  }
  EXPECT_EQ(after->state(), State::Disarmed);  // it never re-arms by itself
  EXPECT_TRUE(r.motors_idle());
}

TEST(FaultInjection, WatchdogCatchesAStalledLoop) {
  Rig r;
  ASSERT_TRUE(r.fly_level());
  const std::uint32_t timeout = r.fc.watchdog().timeout_us();
  ASSERT_EQ(timeout, 5 * r.config.period_us);
  EXPECT_FALSE(r.fc.watchdog().expired(r.clock.now_us()));
  // Cycles run on time: never expired between them.
  for (int k = 0; k < 50; ++k) {
    r.cycle();
    EXPECT_FALSE(r.fc.watchdog().expired(r.clock.now_us()));
  }
  // The loop stops running (a deadlock, an endless loop in a driver). The last cycle started
  // one period ago; 5 periods after that start the watchdog has not expired yet, just after
  // it has.
  r.clock.advance_us(timeout - r.config.period_us);
  EXPECT_FALSE(r.fc.watchdog().expired(r.clock.now_us()));
  r.clock.advance_us(1);
  EXPECT_TRUE(r.fc.watchdog().expired(r.clock.now_us()));
  std::optional<FlightComputer> after;
  reset(r, after);  // what the watchdog does
  EXPECT_EQ(after->state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
}

TEST(FaultInjection, WatchdogCatchesABlockingBusRead) {
  Rig r;
  ASSERT_TRUE(r.fly_level());
  bool expired_during_read = false;
  bool block = true;
  r.mpu.on_read([&] {
    if (!block) return;
    block = false;
    r.clock.advance_us(300000);  // the I²C read hangs for 0.3 s (a stuck SDA line)
    expired_during_read = r.fc.watchdog().expired(r.clock.now_us());
  });
  r.cycle();
  EXPECT_TRUE(expired_during_read);  // a checker running meanwhile sees it and resets
  // And when the read does return, the loop itself cuts the motors (overrun).
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), Fault::LoopOverrun);
  EXPECT_TRUE(r.motors_idle());
}

}  // namespace
}  // namespace fw
