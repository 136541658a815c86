// MPU6050 model and angle estimators.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/estimator.hpp"
#include "sim/imu.hpp"
#include "sim/units.hpp"

namespace {

sim::ImuParams quiet_imu() {
  sim::ImuParams p;
  p.gyro_noise_density_dps_rthz = 0.0;
  p.gyro_bias_dps = 0.0;
  p.gyro_bias_walk_dps_rts = 0.0;
  p.accel_noise_density_ug_rthz = 0.0;
  p.accel_offset_deg = 0.0;
  p.vibration_g_rms = 0.0;
  return p;
}

TEST(Imu, NoiseFreeReadingIsTheAngleToOneLsb) {
  sim::Imu imu(quiet_imu(), 0.02, 1);
  const sim::ImuSample s = imu.sample({sim::deg_to_rad(10.0), sim::deg_to_rad(5.0), 0.0, 0.0});
  EXPECT_NEAR(sim::rad_to_deg(s.accel_angle_rad), 10.0, 0.01);
  EXPECT_NEAR(sim::rad_to_deg(s.gyro_rad_s), 5.0, 500.0 / 32768.0);  // ±500 °/s: 65.5 LSB/(°/s)
}

TEST(Imu, GyroSaturatesAtFullScale) {
  sim::Imu imu(quiet_imu(), 0.02, 1);
  EXPECT_NEAR(sim::rad_to_deg(imu.sample({0.0, sim::deg_to_rad(900.0), 0.0, 0.0}).gyro_rad_s),
              500.0, 0.1);
}

TEST(Imu, MountingOffsetAndBiasAppear) {
  sim::ImuParams p = quiet_imu();
  p.accel_offset_deg = 2.0;
  p.gyro_bias_dps = 0.3;
  sim::Imu imu(p, 0.02, 1);
  const sim::ImuSample s = imu.sample({0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(sim::rad_to_deg(s.accel_angle_rad), 2.0, 0.01);
  EXPECT_NEAR(sim::rad_to_deg(s.gyro_rad_s), 0.3, 0.016);
}

double accel_angle_std_deg(double speed, double ref_speed) {
  sim::ImuParams p = quiet_imu();
  p.vibration_g_rms = 0.05;
  p.vibration_ref_speed_rad_s = ref_speed;
  sim::Imu imu(p, 0.02, 7);
  double sum = 0.0, sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = sim::rad_to_deg(imu.sample({0.0, 0.0, 0.0, speed}).accel_angle_rad);
    sum += a;
    sq += a * a;
  }
  return std::sqrt(sq / n - (sum / n) * (sum / n));
}

TEST(Imu, VibrationGrowsWithRotorSpeedSquared) {
  // 0.05 g on the in-plane axis ≈ 2.87° of accel-angle noise at the reference speed.
  EXPECT_NEAR(accel_angle_std_deg(240.0, 240.0), sim::rad_to_deg(0.05), 0.1);
  EXPECT_NEAR(accel_angle_std_deg(480.0, 240.0) / accel_angle_std_deg(240.0, 240.0), 4.0, 0.25);
  EXPECT_LT(accel_angle_std_deg(0.0, 240.0), 0.01);  // rotors stopped: quantisation only
}

TEST(Imu, DlpfTableMatchesTheRegisterMap) {
  EXPECT_DOUBLE_EQ(sim::dlpf_setting(3).bandwidth_hz, 44.0);
  EXPECT_DOUBLE_EQ(sim::dlpf_setting(3).delay_s, 0.0049);
  EXPECT_DOUBLE_EQ(sim::dlpf_setting(6).delay_s, 0.0190);
}

TEST(Estimator, ComplementaryFilterIsAFirstOrderLagOnTheAccelerometer) {
  sim::EstimatorParams p;  // α = 0.98 at 20 ms: τ = α·Ts/(1 − α) = 0.98 s
  sim::Estimator e(p, 0.02);
  sim::ImuSample s;
  e.update(s);  // starts at 0
  s.accel_angle_rad = 0.1;
  double angle = 0.0;
  for (int k = 0; k < 49; ++k) angle = e.update(s);  // 49 samples ≈ 0.98 s
  EXPECT_NEAR(angle, 0.1 * (1.0 - std::pow(0.98, 49)), 1e-12);
  EXPECT_NEAR(angle / 0.1, 1.0 - std::exp(-1.0), 0.01);
}

TEST(Estimator, GyroPathFollowsFastMotion) {
  sim::EstimatorParams p;
  sim::Estimator e(p, 0.02);
  sim::ImuSample s;
  e.update(s);
  s.gyro_rad_s = 1.0;
  double angle = 0.0;
  for (int k = 1; k <= 5; ++k) {
    s.accel_angle_rad = 0.02 * k;  // consistent accel
    angle = e.update(s);
  }
  EXPECT_NEAR(angle, 0.1, 1e-9);
}

TEST(Estimator, KalmanConvergesToAConstantAngle) {
  sim::EstimatorParams p;
  p.kind = sim::EstimatorKind::Kalman;
  sim::Estimator e(p, 0.02);
  sim::ImuSample s;
  e.update(s);
  s.accel_angle_rad = 0.2;
  double angle = 0.0;
  for (int k = 0; k < 2000; ++k) angle = e.update(s);
  EXPECT_NEAR(angle, 0.2, 1e-3);
}

TEST(Estimator, KalmanBiasLearnsTheGyroBiasTheComplementaryFilterKeeps) {
  // Bar still at 0.2 rad, gyro reading a constant 0.5 °/s bias, noiseless accelerometer.
  const double bias = sim::deg_to_rad(0.5);
  sim::EstimatorParams p;
  p.kind = sim::EstimatorKind::KalmanBias;
  p.kalman_gyro_sigma_dps = 0.3;
  sim::Estimator kalman(p, 0.02);
  sim::Estimator complementary(sim::EstimatorParams{}, 0.02);
  sim::ImuSample s;
  s.accel_angle_rad = 0.2;
  s.gyro_rad_s = bias;
  for (int k = 0; k < 3000; ++k) {  // 60 s
    kalman.update(s);
    complementary.update(s);
  }
  EXPECT_NEAR(kalman.gyro_bias_rad_s(), bias, 1e-3 * bias);
  EXPECT_NEAR(kalman.angle_rad(), 0.2, 1e-6);
  // α/(1 − α)·bias·Ts = 49·0.5 °/s·0.02 s = 0.49°: the offset the bias leaves in the other filter.
  EXPECT_NEAR(complementary.angle_rad() - 0.2, sim::deg_to_rad(0.49), 1e-6);
}

}  // namespace
