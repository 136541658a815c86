// ESC output: pulse limits, frame rate, and the guarded calibration routine.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drivers/esc.hpp"
#include "drivers/esc_calibration.hpp"
#include "sim_hw/fakes.hpp"

namespace fw {
namespace {

TEST(Esc, StartsAtIdleWithFiftyHertzFrames) {
  sim::RecordingPwm pwm;
  Esc esc(pwm);
  ASSERT_TRUE(esc.begin());
  EXPECT_EQ(pwm.frame_hz(), 50u);
  EXPECT_EQ(pwm.pulse_us(), 1000);
  EXPECT_TRUE(esc.at_idle());
}

TEST(Esc, ClampsRoundsAndIdlesOnNaN) {
  sim::RecordingPwm pwm;
  Esc esc(pwm);
  ASSERT_TRUE(esc.begin());
  EXPECT_EQ(esc.write_us(1300.4f), 1300);
  EXPECT_EQ(esc.write_us(1300.6f), 1301);
  EXPECT_EQ(esc.write_us(2500.0f), 2000);
  EXPECT_EQ(esc.write_us(400.0f), 1000);
  EXPECT_EQ(esc.write_us(std::numeric_limits<float>::infinity()), 2000);
  EXPECT_EQ(esc.write_us(std::nanf("")), 1000);
  EXPECT_EQ(pwm.pulse_us(), 1000);
}

TEST(Esc, RefusesImpossibleLimitsAndWritesNothing) {
  sim::RecordingPwm pwm;
  Esc esc(pwm);
  EscLimits l;
  l.min_us = 2000;
  l.max_us = 1000;
  EXPECT_FALSE(esc.begin(l));
  l = {};
  l.frame_hz = 490;
  l.max_us = 2100;  // 2.1 ms does not fit in a 2.04 ms frame
  EXPECT_FALSE(esc.begin(l));
  EXPECT_FALSE(esc.ready());
  esc.write_us(1500.0f);
  EXPECT_TRUE(pwm.history().empty());

  sim::RecordingPwm refusing;
  refusing.refuse_configure();
  Esc esc2(refusing);
  EXPECT_FALSE(esc2.begin());
}

struct CalRig {
  sim::RecordingPwm p1, p2;
  Esc e1{p1}, e2{p2};
  EscCalibration cal{e1, e2};
  CalRig() {
    e1.begin();
    e2.begin();
    cal.set_durations_ms(1000, 500);
  }
};

TEST(EscCalibration, NeedsTheConfirmationToken) {
  CalRig r;
  EXPECT_FALSE(r.cal.start(nullptr, 0));
  EXPECT_FALSE(r.cal.start("", 0));
  EXPECT_FALSE(r.cal.start("confirm", 0));
  EXPECT_FALSE(r.cal.start("CONFIRMED", 0));
  EXPECT_FALSE(r.cal.active());
  EXPECT_EQ(r.p1.pulse_us(), 1000);
  EXPECT_EQ(r.p2.pulse_us(), 1000);
}

TEST(EscCalibration, RunsHighThenLowThenIdle) {
  CalRig r;
  ASSERT_TRUE(r.cal.start("CONFIRM", 0));
  EXPECT_EQ(r.p1.pulse_us(), 2000);
  EXPECT_EQ(r.p2.pulse_us(), 2000);
  EXPECT_EQ(r.cal.tick(999), EscCalibration::Phase::High);
  EXPECT_EQ(r.p1.pulse_us(), 2000);
  EXPECT_EQ(r.cal.tick(1000), EscCalibration::Phase::Low);
  EXPECT_EQ(r.p1.pulse_us(), 1000);
  EXPECT_EQ(r.p2.pulse_us(), 1000);
  EXPECT_EQ(r.cal.tick(1499), EscCalibration::Phase::Low);
  EXPECT_EQ(r.cal.tick(1500), EscCalibration::Phase::Done);
  EXPECT_FALSE(r.cal.active());
  EXPECT_TRUE(r.e1.at_idle());
  EXPECT_TRUE(r.e2.at_idle());
}

TEST(EscCalibration, AbortDropsBothToIdleAtOnce) {
  CalRig r;
  ASSERT_TRUE(r.cal.start("CONFIRM", 0));
  r.cal.abort();
  EXPECT_FALSE(r.cal.active());
  EXPECT_EQ(r.p1.pulse_us(), 1000);
  EXPECT_EQ(r.p2.pulse_us(), 1000);
}

}  // namespace
}  // namespace fw
