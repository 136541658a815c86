// Arming rules: disarmed at boot, armed only on command with the bar near level and the
// outputs at idle, disarmed on command with the motors at idle at once.
#include <gtest/gtest.h>

#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

TEST(Arming, BootsDisarmedWithMotorsAtIdle) {
  Rig r;
  ASSERT_TRUE(r.began);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
  r.cycles(50);  // a second of loop without any command
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
  for (std::uint16_t p : r.pwm1.history()) EXPECT_EQ(p, 1000);
  for (std::uint16_t p : r.pwm2.history()) EXPECT_EQ(p, 1000);
}

TEST(Arming, ArmsOnCommandWhenLevelAndTheNextCycleFlies) {
  Rig r;
  r.theta_deg = 2.0;  // within the 5° arming window
  r.cycles(3);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_EQ(r.fc.state(), State::Armed);
  r.cycle();
  EXPECT_GT(r.pwm1.pulse_us(), 1000);
  EXPECT_GT(r.pwm2.pulse_us(), 1000);
}

TEST(Arming, RefusedWhenTheBarIsNotLevel) {
  Rig r;
  r.theta_deg = 8.0;
  r.cycles(3);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::NotLevel);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  r.cycle();
  EXPECT_TRUE(r.motors_idle());
}

TEST(Arming, RefusedWhileOutputsAreNotIdle) {
  Rig r;
  r.cycles(3);
  r.send("cal esc CONFIRM");  // full-throttle pulses on both outputs
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_EQ(r.pwm1.pulse_us(), 2000);
  r.send("arm");
  EXPECT_NE(r.last_ack_result(), Result::Ok);
  EXPECT_NE(r.fc.state(), State::Armed);
}

TEST(Arming, RefusedWhileTheImuFails) {
  Rig r;
  r.cycles(3);
  r.mpu.fail_always(true);
  r.cycle();
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::ImuUnhealthy);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
}

TEST(Arming, RefusedBeforeTheFirstSample) {
  Rig r;
  r.send("arm");  // no cycle has run: no estimate yet
  EXPECT_EQ(r.last_ack_result(), Result::ImuUnhealthy);
}

TEST(Arming, RefusedWhenTheImuDidNotStart) {
  Rig r(false);
  r.mpu.set_who_am_i(0x00);
  r.begin_ok();
  EXPECT_FALSE(r.began);
  r.cycles(3);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::ImuUnhealthy);
  EXPECT_TRUE(r.motors_idle());
}

TEST(Arming, CorruptedArmCommandIsNotActedOn) {
  Rig r;
  r.cycles(3);
  r.send_raw("arm*00\n");
  r.send_raw("arm\n");
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.fc.command_stats().rejected_total(), 2u);
  ASSERT_EQ(r.acks.size(), 2u);
  EXPECT_EQ(r.acks[0].command, 0);
  EXPECT_EQ(r.acks[0].result, 100 + static_cast<int>(ParseError::BadChecksum));
  r.cycle();
  EXPECT_TRUE(r.motors_idle());
  EXPECT_EQ(r.telemetry.back().rejected, 2);
}

TEST(Arming, DisarmCutsTheMotorsImmediately) {
  Rig r;
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.cycles(5);
  ASSERT_FALSE(r.motors_idle());
  r.send("disarm");  // between cycles: no need to wait for the next one
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
  r.cycle();
  EXPECT_TRUE(r.motors_idle());
}

TEST(Arming, ArmTwiceIsRefusedAndChangesNothing) {
  Rig r;
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  EXPECT_EQ(r.fc.state(), State::Armed);
}

TEST(Arming, ATrajectoryNeedsArming) {
  Rig r;
  r.cycles(3);
  r.send("traj 0 10 1.7");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.send("traj 0 50 1.7");  // beyond the allowed move
  EXPECT_EQ(r.last_ack_result(), Result::OutOfRange);
  r.send("traj 0 10 -1");
  EXPECT_EQ(r.last_ack_result(), Result::OutOfRange);
  r.send("traj 0 10 1.7");
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
}

TEST(Arming, ControllerChoiceOnlyWhileDisarmed) {
  Rig r;
  r.send("set ctrl 1");
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.cycle();
  EXPECT_EQ(r.telemetry.back().controller, static_cast<std::uint8_t>(ControllerKind::Pid));
  r.send("set ctrl 0");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
}

TEST(Arming, AnInvalidControllerCannotArm) {
  Rig r(false);
  TskModel broken = kDefaultModel;
  broken.rule[4][0].error_pct_per_deg = std::nanf("");
  r.began = r.fc.begin(r.config, broken);
  EXPECT_FALSE(r.began);
  r.cycles(3);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::ControllerInvalid);
  r.send("set ctrl 1");  // the PID needs no model
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
}

}  // namespace
}  // namespace fw
