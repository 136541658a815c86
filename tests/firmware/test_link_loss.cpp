// The link-loss policy: armed and holding with no valid command for link_loss_s (2 s), the
// firmware lands, as a flight controller does on RC loss: both pulses ramp linearly to idle
// over land_ramp_ms (2 s), then it disarms and reports Fault::LinkLost. A heartbeat keeps it
// flying; corrupted lines do not; `disarm` during the landing cuts the motors at once.
#include <gtest/gtest.h>

#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

constexpr int kLossCycles = 100;  // link_loss_s 2 s at 50 Hz
constexpr int kRampCycles = 100;  // land_ramp_ms 2000

void fly(Rig& r) {
  ASSERT_EQ(r.arm_level(), Result::Ok);  // the arm command starts the silence
  ASSERT_EQ(r.fc.state(), State::Armed);
}

TEST(LinkLoss, HoldingWithoutCommandsLandsThenDisarms) {
  Rig r;
  fly(r);
  // Silence up to link_loss_s: flying.
  r.cycles(kLossCycles - 5);
  EXPECT_EQ(r.fc.state(), State::Armed);
  EXPECT_FALSE(r.fc.landing());
  const std::uint16_t flying1 = r.pwm1.pulse_us(), flying2 = r.pwm2.pulse_us();
  ASSERT_GT(flying1, 1000);
  ASSERT_GT(flying2, 1000);
  int k = 0;
  while (!r.fc.landing() && k < 20) {
    r.cycle();
    ++k;
  }
  ASSERT_TRUE(r.fc.landing());
  EXPECT_NE(r.telemetry.back().flags & kFlagLanding, 0);
  EXPECT_EQ(r.fc.state(), State::Armed);  // landing, not cut
  // The ramp: pulses never rise, reach idle, and the state turns Disarmed at its end.
  std::uint16_t last1 = r.pwm1.pulse_us(), last2 = r.pwm2.pulse_us();
  int ramp = 0;
  while (r.fc.state() == State::Armed && ramp < 2 * kRampCycles) {
    r.cycle();
    ++ramp;
    EXPECT_LE(r.pwm1.pulse_us(), last1);
    EXPECT_LE(r.pwm2.pulse_us(), last2);
    last1 = r.pwm1.pulse_us();
    last2 = r.pwm2.pulse_us();
    if (ramp == kRampCycles / 2) {  // half-way: about half-way down
      EXPECT_NEAR(r.pwm1.pulse_us(), (flying1 + 1000) / 2, 10);
      EXPECT_NEAR(r.pwm2.pulse_us(), (flying2 + 1000) / 2, 10);
    }
  }
  EXPECT_NEAR(ramp, kRampCycles, 2);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.fc.fault(), Fault::LinkLost);
  EXPECT_TRUE(r.motors_idle());
  EXPECT_EQ(r.telemetry.back().state, static_cast<std::uint8_t>(State::Disarmed));
  EXPECT_EQ(r.telemetry.back().fault, static_cast<std::uint8_t>(Fault::LinkLost));
  EXPECT_EQ(r.telemetry.back().flags & kFlagLanding, 0);
  r.cycles(50);
  EXPECT_TRUE(r.motors_idle());  // stays down
  r.send("arm");                 // and arms again normally once the link is back
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
}

TEST(LinkLoss, AHeartbeatKeepsItFlying) {
  Rig r;
  fly(r);
  for (int k = 0; k < 3 * kLossCycles; ++k) {
    r.cycle();
    if (k % 10 == 0) r.send("ping");
  }
  EXPECT_EQ(r.fc.state(), State::Armed);
  EXPECT_FALSE(r.fc.landing());
  EXPECT_FALSE(r.motors_idle());
}

TEST(LinkLoss, CorruptedLinesDoNotKeepTheLinkAlive) {
  Rig r;
  fly(r);
  for (int k = 0; k < kLossCycles + 5; ++k) {
    r.cycle();
    r.send_raw("ping*00\n");
  }
  EXPECT_TRUE(r.fc.landing());
}

TEST(LinkLoss, TheTimeoutIsAParameter) {
  Rig r;
  r.send("set link_loss_s 5");
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  r.send("set link_loss_s 0.1");  // below the 0.5 s minimum
  EXPECT_EQ(r.last_ack_result(), Result::OutOfRange);
  fly(r);
  r.cycles(240);  // 4.8 s
  EXPECT_FALSE(r.fc.landing());
  r.cycles(15);
  EXPECT_TRUE(r.fc.landing());
}

TEST(LinkLoss, LandingRefusesAMoveAndDisarmCutsAtOnce) {
  Rig r;
  fly(r);
  r.cycles(kLossCycles + 5);
  ASSERT_TRUE(r.fc.landing());
  r.send("traj 0 10 2");  // the link is back, but the landing does not turn into a move
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  r.cycle();
  EXPECT_TRUE(r.fc.landing());
  r.send("disarm");
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_TRUE(r.motors_idle());
  EXPECT_FALSE(r.fc.landing());
  EXPECT_EQ(r.fc.fault(), Fault::None);  // disarmed by the user, not by the policy
}

}  // namespace
}  // namespace fw
