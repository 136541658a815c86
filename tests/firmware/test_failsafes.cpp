// Every failsafe, each triggered while flying: the motors are at idle in the same cycle that
// detects the fault, the state latches in Failsafe, and only a disarm clears it.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "core/models/tsk2_model.hpp"
#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

// Armed and flying for a few cycles.
void fly(Rig& r) { ASSERT_TRUE(r.fly_level()); }

void expect_failsafe(Rig& r, Fault f) {
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), f) << to_string(r.fc.fault());
  EXPECT_TRUE(r.motors_idle());
  EXPECT_EQ(r.telemetry.back().pulse1_us, 1000);
  EXPECT_EQ(r.telemetry.back().pulse2_us, 1000);
}

void expect_latched_until_disarm(Rig& r) {
  r.cycles(10);
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_TRUE(r.motors_idle());
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  r.send("disarm");
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
}

TEST(Failsafe, AngleBeyondTheLimit) {
  Rig r;
  r.send("set link_loss_s 30");  // 8 s of silence follow: no link-loss landing meanwhile
  fly(r);
  r.theta_deg = 34.0;  // inside the 35° limit: estimate lags, give it time
  r.rate_dps = 0.0;
  for (int k = 0; k < 200 && r.fc.state() == State::Armed; ++k) {
    r.cycle();
    if (r.fc.state() == State::Armed) {
      EXPECT_FALSE(r.motors_idle());
    }
  }
  EXPECT_EQ(r.fc.state(), State::Armed);  // 34° is allowed
  r.theta_deg = 40.0;
  int cycles = 0;
  while (r.fc.state() == State::Armed && cycles < 200) {
    r.cycle();
    ++cycles;
  }
  // The cycle whose estimate crossed 35° is the one that cut the motors.
  EXPECT_GT(std::abs(r.telemetry.back().theta_deg), 35.0f);
  expect_failsafe(r, Fault::AngleLimit);
  expect_latched_until_disarm(r);
}

TEST(Failsafe, ImuStuckValues) {
  Rig r;
  fly(r);
  r.mpu.freeze(true);  // registers stop updating: same 14 bytes every read
  int cycles = 0;
  while (r.fc.state() == State::Armed && cycles < 50) {
    r.cycle();
    ++cycles;
    if (r.fc.state() == State::Armed) {
      EXPECT_FALSE(r.motors_idle());
    }
  }
  EXPECT_EQ(cycles, 9);  // 10 identical samples: the one before freezing and 9 frozen reads
  expect_failsafe(r, Fault::ImuImplausible);
  EXPECT_EQ(r.fc.imu_health(), ImuHealth::Stuck);
  expect_latched_until_disarm(r);
}

// One bad IMU read while flying: the same cycle fails safe, and the failsafe holds after the
// IMU is fine again.
struct ImuFaultCase {
  const char* name;
  void (*corrupt)(Rig&);
  Fault fault;
  ImuHealth health;
};
void PrintTo(const ImuFaultCase& c, std::ostream* os) { *os << c.name; }

class ImuFault : public ::testing::TestWithParam<ImuFaultCase> {};

TEST_P(ImuFault, FailsSafeInTheCycleThatReadsIt) {
  const ImuFaultCase& c = GetParam();
  Rig r;
  fly(r);
  c.corrupt(r);
  r.cycle();
  expect_failsafe(r, c.fault);
  EXPECT_EQ(r.fc.imu_health(), c.health);
  expect_latched_until_disarm(r);
}

INSTANTIATE_TEST_SUITE_P(
    Failsafe, ImuFault,
    ::testing::Values(ImuFaultCase{"read_error",
                                   [](Rig& r) { r.mpu.fail_next(1); },  // one NAKed burst read
                                   Fault::ImuRead, ImuHealth::ReadError},
                      ImuFaultCase{"all_zeros",  // the classic "MPU reads 0.0"
                                   [](Rig& r) {
                                     r.update_sensor = false;
                                     for (int i = 0; i < 7; ++i) r.mpu.set_raw(i, 0);
                                   },
                                   Fault::ImuImplausible, ImuHealth::AccelOutOfBand},
                      ImuFaultCase{"saturated_gyro",
                                   [](Rig& r) {
                                     r.update_sensor = false;
                                     r.write_pose();
                                     r.mpu.set_raw(5, 32767);
                                   },
                                   Fault::ImuImplausible, ImuHealth::Saturated}),
    [](const ::testing::TestParamInfo<ImuFaultCase>& i) { return std::string(i.param.name); });

TEST(Failsafe, LoopOverrunByExecutionTime) {
  Rig r;
  fly(r);
  // The clock reads at the cycle's start and end are 21 ms apart: longer than the period.
  r.clock.set_cost_per_call_us(21000);
  r.cycle();
  expect_failsafe(r, Fault::LoopOverrun);
  EXPECT_EQ(r.telemetry.back().cycle_us, 21000);
  r.clock.set_cost_per_call_us(0);
  expect_latched_until_disarm(r);
}

TEST(Failsafe, LoopOverrunByAMissedPeriod) {
  Rig r;
  fly(r);
  r.clock.advance_us(45000);  // the next cycle starts more than a period late
  r.cycle();
  expect_failsafe(r, Fault::LoopOverrun);
}

TEST(Failsafe, LinkTimeoutDuringATrajectory) {
  Rig r;
  fly(r);
  r.send("traj 0 10 5");
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  int cycles = 0;
  while (r.fc.state() == State::Armed && cycles < 100) {
    r.cycle();
    ++cycles;
    if (r.fc.state() == State::Armed) {
      EXPECT_FALSE(r.motors_idle());
    }
  }
  // The command came just before cycle 1; cycle k starts (k - 1) * 20 ms later, so cycle 27
  // is the first with more than 0.5 s of silence.
  EXPECT_EQ(cycles, 27);
  expect_failsafe(r, Fault::LinkTimeout);
  expect_latched_until_disarm(r);
}

TEST(Failsafe, NoLinkTimeoutWhileCommandsKeepComing) {
  Rig r;
  fly(r);
  r.send("traj 0 10 3");
  for (int k = 0; k < 150; ++k) {
    r.cycle();
    if (k % 10 == 0) r.send("ping");
  }
  EXPECT_EQ(r.fc.state(), State::Armed);
}

// Holding, the link timeout does not apply; the link-loss landing does, after link_loss_s
// (2 s, test_link_loss.cpp).
TEST(Failsafe, NoLinkTimeoutWhenHoldingWithoutATrajectory) {
  Rig r;
  fly(r);
  r.cycles(90);  // 1.8 s of silence, no move running
  EXPECT_EQ(r.fc.state(), State::Armed);
  EXPECT_FALSE(r.motors_idle());
  EXPECT_FALSE(r.fc.landing());
}

TEST(Failsafe, CorruptedCommandsDoNotKeepTheLinkAlive) {
  Rig r;
  fly(r);
  r.send("traj 0 10 5");
  for (int k = 0; k < 40; ++k) {
    r.cycle();
    r.send_raw("ping*00\n");  // bad checksum every cycle
  }
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), Fault::LinkTimeout);
  EXPECT_TRUE(r.motors_idle());
}

TEST(Failsafe, ControllerFault) {
  // A model whose consequents overflow for large errors: the engine reports a non-finite
  // output (and falls back); the loop must not fly on it.
  Rig r(false);
  TskModel hot = kDefaultModel;
  for (auto& rule : hot.rule) rule[0].error_pct_per_deg = 3e38f;
  const FirmwareProfile profile{&hot, &kTsk2Model, nullptr, 0};
  const ProfileEngines engines = build_engines(profile);
  ASSERT_TRUE(r.fc.begin(r.config, profile, engines));
  fly(r);                 // near zero error the outputs are still finite
  r.send("traj 0 10 0");  // a step: e = 10 degrees
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  r.cycle();
  expect_failsafe(r, Fault::Controller);
  EXPECT_NE(r.telemetry.back().law_status, 0);
  expect_latched_until_disarm(r);
}

TEST(Failsafe, FaultsWhileDisarmedAreReportedButChangeNothing) {
  Rig r;
  r.cycles(3);
  r.mpu.fail_next(1);
  r.cycle();
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.fc.fault(), Fault::ImuRead);
  EXPECT_TRUE(r.motors_idle());
  r.cycles(2);
  EXPECT_EQ(r.arm_level(), Result::Ok);  // healthy again: arming clears the record
  EXPECT_EQ(r.fc.fault(), Fault::None);
}

}  // namespace
}  // namespace fw

namespace fw {
namespace {

TEST(Failsafe, ParameterCommandsDoNotHideAStuckImu) {
  test::Rig r;
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.cycles(5);
  r.mpu.freeze(true);
  for (int k = 0; k < 12 && r.fc.state() == State::Armed; ++k) {
    r.send("set kp 15");  // re-applies the parameters every cycle
    r.cycle();
  }
  EXPECT_EQ(r.fc.state(), State::Failsafe);
  EXPECT_EQ(r.fc.fault(), Fault::ImuImplausible);
  EXPECT_TRUE(r.motors_idle());
}

}  // namespace
}  // namespace fw
