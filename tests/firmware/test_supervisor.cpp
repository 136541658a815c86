// The arming state machine on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "core/supervisor.hpp"

namespace fw {
namespace {

ArmCheck good() { return ArmCheck{0.5f, true, true, true}; }

TEST(Supervisor, StartsDisarmed) {
  Supervisor s;
  EXPECT_EQ(s.state(), State::Disarmed);
  EXPECT_FALSE(s.motors_enabled());
}

TEST(Supervisor, ArmingChecksInOrder) {
  Supervisor s;
  ArmCheck c = good();
  c.estimate_valid = false;
  EXPECT_EQ(s.request_arm(c), Result::ImuUnhealthy);
  c = good();
  c.controller_valid = false;
  EXPECT_EQ(s.request_arm(c), Result::ControllerInvalid);
  c = good();
  c.outputs_idle = false;
  EXPECT_EQ(s.request_arm(c), Result::NotIdle);
  c = good();
  c.theta_deg = -5.5f;
  EXPECT_EQ(s.request_arm(c), Result::NotLevel);
  c.theta_deg = std::nanf("");
  EXPECT_EQ(s.request_arm(c), Result::NotLevel);
  EXPECT_EQ(s.state(), State::Disarmed);
  EXPECT_EQ(s.request_arm(good()), Result::Ok);
  EXPECT_TRUE(s.motors_enabled());
}

TEST(Supervisor, EveryFaultLatchesUntilDisarm) {
  for (Fault f : {Fault::AngleLimit, Fault::ImuRead, Fault::ImuImplausible, Fault::LoopOverrun,
                  Fault::LinkTimeout, Fault::Controller}) {
    Supervisor s;
    ASSERT_EQ(s.request_arm(good()), Result::Ok);
    s.trip(f);
    EXPECT_EQ(s.state(), State::Failsafe) << to_string(f);
    EXPECT_FALSE(s.motors_enabled());
    EXPECT_EQ(s.fault(), f);
    s.trip(Fault::AngleLimit);  // a later consequence does not overwrite the cause
    EXPECT_EQ(s.fault(), f);
    EXPECT_EQ(s.request_arm(good()), Result::WrongState);
    s.disarm();
    EXPECT_EQ(s.state(), State::Disarmed);
    EXPECT_EQ(s.request_arm(good()), Result::Ok);
  }
}

TEST(Supervisor, CalibrationOnlyFromDisarmed) {
  Supervisor s;
  EXPECT_EQ(s.begin_calibration(), Result::Ok);
  EXPECT_EQ(s.begin_calibration(), Result::Busy);
  EXPECT_EQ(s.request_arm(good()), Result::WrongState);
  s.trip(Fault::ImuRead);  // recorded, no state change: motors are not enabled anyway
  EXPECT_EQ(s.state(), State::Calibrating);
  s.end_calibration();
  ASSERT_EQ(s.request_arm(good()), Result::Ok);
  EXPECT_EQ(s.begin_calibration(), Result::WrongState);
}

}  // namespace
}  // namespace fw
