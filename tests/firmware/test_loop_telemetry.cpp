// The loop's output: one telemetry frame per cycle with what the loop did; fixed-rate timing.
#include <gtest/gtest.h>

#include "core/loop_timer.hpp"
#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

TEST(LoopTelemetry, OneFramePerCycleInOrder) {
  Rig r;
  r.cycles(100);
  ASSERT_EQ(r.telemetry.size(), 100u);
  for (std::size_t k = 0; k < r.telemetry.size(); ++k) {
    EXPECT_EQ(r.telemetry[k].seq, k);
    EXPECT_EQ(r.telemetry[k].time_ms, 20u * k);
  }
  EXPECT_EQ(r.decoder.stats().rejected(), 0u);
  // The TSK law flies by default: each cycle a telemetry frame of 36 bytes and the rule
  // degrees of 24, 3000 B/s at 50 Hz.
  ASSERT_EQ(r.degrees.size(), 100u);
  for (std::size_t k = 0; k < r.degrees.size(); ++k) EXPECT_EQ(r.degrees[k].seq, k);
  EXPECT_EQ(r.sink.bytes().size(), 100u * (kTelemetryFrameSize + kRuleDegreesFrameSize));
}

TEST(LoopTelemetry, ReportsReferenceEstimateAndPulsesWhileFlying) {
  Rig r;
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.send("traj 0 10 1");
  for (int k = 0; k < 250; ++k) {
    // A bar that follows the reference exactly (angle, not rate: the estimate catches up
    // through the accelerometer path, hence the long run).
    r.theta_deg = static_cast<double>(r.telemetry.back().ref_deg);
    r.cycle();
    if (k % 10 == 0) r.send("ping");
  }
  const Telemetry& t = r.telemetry.back();
  EXPECT_EQ(t.state, static_cast<std::uint8_t>(State::Armed));
  EXPECT_NEAR(t.ref_deg, 10.0f, 0.01f);
  EXPECT_NEAR(t.theta_deg, 10.0f, 0.5f);
  EXPECT_EQ(t.pulse1_us, r.pwm1.pulse_us());
  EXPECT_EQ(t.pulse2_us, r.pwm2.pulse_us());
  EXPECT_GE(t.pulse1_us, 1260);  // the default command mapping, 1300 ± 40 µs
  EXPECT_LE(t.pulse1_us, 1340);
  EXPECT_NE(t.flags & kFlagImuReady, 0);
}

TEST(LoopTelemetry, PollRunsAtTheFixedRate) {
  Rig r;
  int ran = 0;
  for (int us = 0; us < 1000000; us += 500) {  // poll every 0.5 ms for a second
    if (r.fc.poll()) ++ran;
    r.clock.advance_us(500);
  }
  EXPECT_EQ(ran, 50);
}

TEST(LoopTimer, DeadlinesDoNotDrift) {
  LoopTimer t(20000);
  EXPECT_TRUE(t.start_cycle(1000));
  EXPECT_FALSE(t.due(20999));
  EXPECT_TRUE(t.due(21000));
  EXPECT_TRUE(t.start_cycle(21700));   // 0.7 ms late
  EXPECT_TRUE(t.due(41000));           // next deadline unchanged by the jitter
  EXPECT_FALSE(t.start_cycle(85000));  // over a period late: a missed frame
  EXPECT_FALSE(t.due(104999));
  EXPECT_TRUE(t.due(105000));
}

TEST(LoopTimer, SurvivesTheMicrosecondWrap) {
  LoopTimer t(20000);
  EXPECT_TRUE(t.start_cycle(0xFFFFF000u));
  EXPECT_TRUE(t.due(0xFFFFF000u + 20000u));  // wrapped past zero
  EXPECT_TRUE(t.start_cycle(0xFFFFF000u + 20000u));
}

}  // namespace
}  // namespace fw

namespace fw {
namespace {

// The sign chain the README's first power-up checks on hardware: rotor 1's end up reads
// θ > 0, and a bar below its reference gets more thrust on rotor 1 (τ = L (F1 - F2)).
TEST(SignConvention, Rotor1UpIsPositiveAndLowBarPushesRotor1) {
  Rig r;
  r.theta_deg = 4.0;
  r.rate_dps = 0.0;
  r.cycles(3);
  EXPECT_NEAR(r.telemetry.back().theta_deg, 4.0f, 0.05f);
  r.theta_deg = 0.0;
  r.rate_dps = 30.0;  // rising: positive rate
  r.cycle();
  EXPECT_NEAR(r.telemetry.back().rate_dps, 30.0f, 0.1f);

  Rig pid;
  pid.send("set ctrl 1");
  pid.theta_deg = -3.0;  // rotor 1's end low, reference 0 after arming
  pid.cycles(3);
  pid.send("arm");
  ASSERT_EQ(pid.last_ack_result(), Result::Ok);
  pid.cycle();
  EXPECT_GT(pid.pwm1.pulse_us(), pid.pwm2.pulse_us());
}

}  // namespace
}  // namespace fw
