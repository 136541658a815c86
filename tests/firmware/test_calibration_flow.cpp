// Calibration commands inside the running loop: gyro bias, level zero (both persisted) and the
// ESC throttle range behind its confirmation token.
#include <gtest/gtest.h>

#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

TEST(CalibrationFlow, GyroBiasIsMeasuredAppliedAndStored) {
  Rig r;
  r.rate_dps = 1.5;  // a zero-rate offset while the bar is still
  r.cycles(3);
  r.send("cal gyro");
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_EQ(r.fc.state(), State::Calibrating);
  r.cycles(100);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_EQ(r.acks.back().command, static_cast<std::uint8_t>(CommandCode::CalGyro));
  // Sensor axis y reads -θ' with the default mounting: the bias is -1.5 °/s on that axis.
  EXPECT_NEAR(control::rad_to_deg(r.fc.calibration().gyro_bias_rad_s[1]), -1.5f, 0.02f);
  EXPECT_EQ(r.storage.saves(), 1);
  r.cycle();
  EXPECT_NEAR(r.telemetry.back().rate_dps, 0.0f, 0.05f);
  EXPECT_TRUE(r.motors_idle());

  // A reboot loads it back.
  Rig again(false);
  again.storage.bytes() = r.storage.bytes();
  again.begin_ok();
  EXPECT_NEAR(again.fc.calibration().gyro_bias_rad_s[1], r.fc.calibration().gyro_bias_rad_s[1],
              1e-9f);
}

TEST(CalibrationFlow, GyroCalibrationRefusedIfTheBarMoves) {
  Rig r;
  r.cycles(3);
  r.send("cal gyro");
  r.cycles(10);
  r.rate_dps = 20.0;
  r.cycles(5);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.last_ack_result(), Result::Moved);
  EXPECT_EQ(r.storage.saves(), 0);
  EXPECT_EQ(r.fc.calibration().gyro_bias_rad_s[1], 0.0f);
}

TEST(CalibrationFlow, LevelOffsetBecomesTheZero) {
  Rig r;
  r.theta_deg = 1.2;  // the "level" bar reads 1.2° (IMU mounting error)
  r.cycles(3);
  r.send("cal level");
  r.cycles(50);
  EXPECT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_NEAR(control::rad_to_deg(r.fc.calibration().level_offset_rad), 1.2f, 0.02f);
  r.cycles(2);
  EXPECT_NEAR(r.telemetry.back().theta_deg, 0.0f, 0.05f);
}

TEST(CalibrationFlow, StorageFailureIsReportedButTheValueIsUsed) {
  Rig r;
  r.storage.fail_saves(true);
  r.theta_deg = 1.0;
  r.cycles(3);
  r.send("cal level");
  r.cycles(50);
  EXPECT_EQ(r.last_ack_result(), Result::StorageError);
  EXPECT_NEAR(control::rad_to_deg(r.fc.calibration().level_offset_rad), 1.0f, 0.02f);
}

TEST(CalibrationFlow, CalibrationRefusedWhileArmed) {
  Rig r;
  ASSERT_EQ(r.arm_level(), Result::Ok);
  r.send("cal gyro");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  r.send("cal esc CONFIRM");
  EXPECT_EQ(r.last_ack_result(), Result::WrongState);
  EXPECT_EQ(r.fc.state(), State::Armed);
}

TEST(CalibrationFlow, EscCalibrationNeedsTheTokenThenRunsItsSequence) {
  Rig r;
  r.config.esc_cal_high_ms = 200;
  r.config.esc_cal_low_ms = 100;
  r.begin_ok();
  r.cycles(3);
  r.send("cal esc");
  EXPECT_EQ(r.last_ack_result(), Result::NotConfirmed);
  r.send("cal esc confirm");
  EXPECT_EQ(r.last_ack_result(), Result::NotConfirmed);
  r.cycle();
  EXPECT_TRUE(r.motors_idle());

  r.send("cal esc CONFIRM");
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  EXPECT_EQ(r.pwm1.pulse_us(), 2000);
  EXPECT_EQ(r.pwm2.pulse_us(), 2000);
  r.cycles(9);  // 180 ms: still high
  EXPECT_EQ(r.pwm1.pulse_us(), 2000);
  r.cycles(2);
  EXPECT_EQ(r.pwm1.pulse_us(), 1000);
  EXPECT_NE(r.telemetry.back().flags & kFlagEscCalibration, 0);
  r.cycles(6);
  EXPECT_EQ(r.fc.state(), State::Disarmed);
  EXPECT_EQ(r.acks.back().command, static_cast<std::uint8_t>(CommandCode::CalEsc));
  EXPECT_TRUE(r.motors_idle());
}

TEST(CalibrationFlow, EscCalibrationAbortsOnDisarmOrStop) {
  for (const char* abort : {"disarm", "stop"}) {
    Rig r;
    r.cycles(3);
    r.send("cal esc CONFIRM");
    ASSERT_EQ(r.pwm1.pulse_us(), 2000);
    r.send(abort);
    EXPECT_TRUE(r.motors_idle()) << abort;
    EXPECT_EQ(r.fc.state(), State::Disarmed) << abort;
    r.cycles(3);
    EXPECT_TRUE(r.motors_idle()) << abort;
  }
}

}  // namespace
}  // namespace fw
