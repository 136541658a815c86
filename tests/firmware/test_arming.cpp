// Arming rules: disarmed at boot, armed only on command with the bar near level and the
// outputs at idle, disarmed on command with the motors at idle at once.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "core/models/tsk2_model.hpp"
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

// Each reason to refuse "arm": the answer names it, the state stays disarmed and the outputs
// never leave what they were doing.
struct RefusalCase {
  const char* name;
  bool begin;  // the rig starts its firmware (false: prepare() does)
  void (*prepare)(Rig&);
  Result result;
  bool idle_after = true;  // the outputs are at idle afterwards
};
void PrintTo(const RefusalCase& c, std::ostream* os) { *os << c.name; }

class ArmRefused : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(ArmRefused, SaysWhyAndStaysDisarmed) {
  const RefusalCase& c = GetParam();
  Rig r(c.begin);
  c.prepare(r);
  r.send("arm");
  EXPECT_EQ(r.last_ack_result(), c.result) << to_string(r.last_ack_result());
  EXPECT_NE(r.fc.state(), State::Armed);
  r.cycle();
  EXPECT_EQ(r.motors_idle(), c.idle_after);
}

INSTANTIATE_TEST_SUITE_P(
    Arming, ArmRefused,
    ::testing::Values(RefusalCase{"bar_not_level", true,
                                  [](Rig& r) {
                                    r.theta_deg = 8.0;  // outside the 5° arming window
                                    r.cycles(3);
                                  },
                                  Result::NotLevel},
                      RefusalCase{
                          "outputs_not_idle", true,
                          [](Rig& r) {
                            r.cycles(3);
                            r.send("cal esc CONFIRM");  // full-throttle pulses on both outputs
                            ASSERT_EQ(r.last_ack_result(), Result::Ok);
                            EXPECT_EQ(r.pwm1.pulse_us(), 2000);
                          },
                          Result::WrongState, false},  // ESC calibration is a state of its own
                      RefusalCase{"imu_fails", true,
                                  [](Rig& r) {
                                    r.cycles(3);
                                    r.mpu.fail_always(true);
                                    r.cycle();
                                  },
                                  Result::ImuUnhealthy},
                      RefusalCase{"before_the_first_sample", true,
                                  [](Rig&) {},  // no cycle has run: no estimate yet
                                  Result::ImuUnhealthy},
                      RefusalCase{"imu_did_not_start", false,
                                  [](Rig& r) {
                                    r.mpu.set_who_am_i(0x00);
                                    r.begin_ok();
                                    EXPECT_FALSE(r.began);
                                    r.cycles(3);
                                  },
                                  Result::ImuUnhealthy}),
    [](const ::testing::TestParamInfo<RefusalCase>& i) { return std::string(i.param.name); });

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
  const FirmwareProfile profile{&broken, &kTsk2Model, nullptr, 0};
  const ProfileEngines engines = build_engines(profile);
  r.began = r.fc.begin(r.config, profile, engines);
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
