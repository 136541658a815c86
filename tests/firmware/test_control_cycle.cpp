// The portable control cycle's parts: estimator, trajectory, pulse map, the two laws.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core/models/paper_shaped_model.hpp"

namespace fw {
namespace {

TEST(ComplementaryFilter, StartsAtTheAccelerometerAndHasItsTimeConstant) {
  ComplementaryFilter f;
  EXPECT_FLOAT_EQ(f.update(0.0f, 0.2f, 0.02f), 0.2f);
  // A step of the accelerometer angle with no rate decays like alpha^k.
  ComplementaryFilter g;
  g.update(0.0f, 0.0f, 0.02f);
  float theta = 0.0f;
  for (int k = 0; k < 49; ++k) theta = g.update(0.0f, 1.0f, 0.02f);
  // After tau = alpha*Ts/(1-alpha) = 0.98 s (49 samples) about 1 - 1/e of the step.
  EXPECT_NEAR(theta, 1.0f - std::pow(0.98f, 49.0f), 1e-5f);
  EXPECT_NEAR(theta, 0.63f, 0.02f);
}

TEST(ComplementaryFilter, FollowsTheGyroShortTerm) {
  ComplementaryFilter f;
  f.update(0.0f, 0.0f, 0.02f);
  const float theta = f.update(1.0f, 0.0f, 0.02f);  // 1 rad/s for one sample
  EXPECT_NEAR(theta, 0.98f * 0.02f, 1e-7f);
}

TEST(Trajectory, ParabolicMoveHitsItsKeyPoints) {
  Trajectory t;
  t.start(-10.0f, 10.0f, 1.7f);
  EXPECT_FLOAT_EQ(t.at(0.0f), -10.0f);
  EXPECT_NEAR(t.at(0.425f), -10.0f + 2.0f * 20.0f * 0.0625f, 1e-5f);  // tau = 1/4
  EXPECT_NEAR(t.at(0.85f), 0.0f, 1e-5f);                              // midpoint
  EXPECT_NEAR(t.at(1.275f), 10.0f - 2.0f * 20.0f * 0.0625f, 1e-5f);
  EXPECT_TRUE(t.running());
  EXPECT_FLOAT_EQ(t.at(1.7f), 10.0f);
  EXPECT_FALSE(t.running());
  EXPECT_FLOAT_EQ(t.at(0.1f), 10.0f);  // holds afterwards
}

TEST(Trajectory, ZeroDurationIsAStep) {
  Trajectory t;
  t.start(0.0f, 5.0f, 0.0f);
  EXPECT_FLOAT_EQ(t.at(0.0f), 5.0f);
  EXPECT_FALSE(t.running());
}

TEST(PulseMap, MapsTheWindowAndClamps) {
  PulseMap m;                                   // the simulator's default window, 1280-1320 us
  EXPECT_FLOAT_EQ(m.pulse_us(50.0f), 1300.0f);  // the base pulse
  EXPECT_FLOAT_EQ(m.pulse_us(0.0f), 1280.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(100.0f), 1320.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(-20.0f), 1280.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(500.0f), 1320.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(std::nanf("")), 1280.0f);
}

TEST(TskLaw, EvaluatesAnErrorOnlyModelLikeTheLibrary) {
  TskLaw law;
  ASSERT_EQ(law.configure(kPaperShapedModel), tsk::Status::Ok);
  paper_shaped::Fast<float> reference;  // the same system built by the library's own helper
  ASSERT_EQ(paper_shaped::build(reference), tsk::Status::Ok);
  for (float e_deg = -29.5f; e_deg <= 29.5f; e_deg += 0.25f) {
    const RotorCommand c = law.update(deg_to_rad(e_deg), 0.0f, 0.02f);
    float u[2];
    ASSERT_EQ(reference.evaluate(e_deg, u), tsk::Status::Ok);
    EXPECT_EQ(c.status, 0);
    // The law clamps to the command window [0, 100] %.
    EXPECT_NEAR(c.u1_pct, clampf(u[0], 0.0f, 100.0f), 1e-3f) << e_deg;
    EXPECT_NEAR(c.u2_pct, clampf(u[1], 0.0f, 100.0f), 1e-3f) << e_deg;
  }
  // Beyond the input range the error is clamped, not extrapolated.
  EXPECT_NEAR(law.update(deg_to_rad(80.0f), 0.0f, 0.02f).u1_pct,
              law.update(deg_to_rad(30.0f), 0.0f, 0.02f).u1_pct, 1e-4f);
  // NaN estimate: the engine's fallback, flagged.
  const RotorCommand bad = law.update(0.0f, std::nanf(""), 0.02f);
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(std::isfinite(bad.u1_pct));
}

TEST(TskLaw, DefaultModelHoversAndAddsRateAndIntegralTerms) {
  TskLaw law;
  ASSERT_EQ(law.configure(kDefaultModel), tsk::Status::Ok);
  const auto& z = kDefaultModel.rule[7];     // Z, alone at e = 0
  const auto& sp = kDefaultModel.rule[9];    // SP, alone at its peak e = 0.5°
  const auto& msp = kDefaultModel.rule[10];  // MSP, peak at 1°
  ASSERT_FLOAT_EQ(kDefaultModel.peak_deg[9], 0.5f);
  ASSERT_FLOAT_EQ(kDefaultModel.peak_deg[10], 1.0f);
  const RotorCommand level = law.update(0.0f, 0.0f, 0.02f);
  EXPECT_NEAR(level.u1_pct, z[0].offset_pct, 1e-4f);
  EXPECT_NEAR(level.u2_pct, z[1].offset_pct, 1e-4f);
  // A constant 0.5° error: SP's line on each rotor, plus the integral term of one sample.
  law.reset();
  RotorCommand c = law.update(deg_to_rad(0.5f), 0.0f, 0.02f);
  EXPECT_NEAR(
      c.u1_pct,
      sp[0].offset_pct + sp[0].error_pct_per_deg * 0.5f + sp[0].integral_pct_per_deg_s * 0.01f,
      1e-3f);
  EXPECT_NEAR(
      c.u2_pct,
      sp[1].offset_pct + sp[1].error_pct_per_deg * 0.5f + sp[1].integral_pct_per_deg_s * 0.01f,
      1e-3f);
  c = law.update(deg_to_rad(0.5f), 0.0f, 0.02f);
  EXPECT_NEAR(law.signals().integral, 0.02f, 1e-6f);
  // e = 0.6° lies between SP and MSP (degrees 0.8 and 0.2), growing 0.1° per sample: ė = 5 °/s.
  c = law.update(deg_to_rad(0.6f), 0.0f, 0.02f);
  EXPECT_NEAR(law.signals().rate, 5.0f, 1e-3f);
  const float curve = 0.8f * (sp[0].offset_pct + sp[0].error_pct_per_deg * 0.6f) +
                      0.2f * (msp[0].offset_pct + msp[0].error_pct_per_deg * 0.6f);
  EXPECT_NEAR(c.u1_pct,
              curve + sp[0].rate_pct_per_deg_s * 5.0f +
                  sp[0].integral_pct_per_deg_s * law.signals().integral,
              2e-3f);
}

TEST(TskLaw, ClampsToTheWindowAndFreezesTheIntegralWhileSaturated) {
  TskLaw law;
  ASSERT_EQ(law.configure(kDefaultModel), tsk::Status::Ok);
  RotorCommand c{};
  for (int k = 0; k < 10; ++k) c = law.update(deg_to_rad(20.0f), 0.0f, 0.02f);
  EXPECT_FLOAT_EQ(c.u1_pct, 100.0f);
  EXPECT_FLOAT_EQ(c.u2_pct, 0.0f);
  // Only the first sample integrated (the outputs were not yet known to saturate).
  EXPECT_NEAR(law.signals().integral, 20.0f * 0.02f, 1e-5f);
}

TEST(TskLaw, AnInvalidModelIsRefused) {
  TskModel m = kDefaultModel;
  m.peak_deg[3] = m.peak_deg[10];  // breaks the left-to-right order
  TskLaw law;
  EXPECT_NE(law.configure(m), tsk::Status::Ok);
  EXPECT_FALSE(law.valid());
}

TEST(PidLaw, DifferentialWithDerivativeOnRateAndAntiWindup) {
  PidLaw pid;
  const RotorCommand c = pid.update(deg_to_rad(2.0f), 0.0f, 0.0f, 0.02f);
  EXPECT_GT(c.u1_pct, 50.0f);
  EXPECT_NEAR(c.u1_pct - 50.0f, 50.0f - c.u2_pct, 1e-4f);
  // Moving up fast damps the command.
  PidLaw p2;
  const RotorCommand d = p2.update(0.0f, 0.0f, deg_to_rad(20.0f), 0.02f);
  EXPECT_LT(d.u1_pct, 50.0f);
  // A long saturation does not wind the integral beyond the output limit.
  PidLaw p3;
  for (int k = 0; k < 10000; ++k) p3.update(deg_to_rad(30.0f), 0.0f, 0.0f, 0.02f);
  const RotorCommand back = p3.update(deg_to_rad(-30.0f), 0.0f, 0.0f, 0.02f);
  EXPECT_LT(back.u1_pct, 50.0f + 37.5f);
}

TEST(ControlCycle, RunsEstimatorReferenceLawAndPulses) {
  ControlCycle cycle;
  ASSERT_EQ(cycle.configure(kDefaultModel), tsk::Status::Ok);
  ImuSample s;
  s.accel_m_s2[2] = kStandardGravity;  // level
  CycleOutput out = cycle.run(s, 0.02f);
  EXPECT_FLOAT_EQ(out.theta_rad, 0.0f);
  EXPECT_FLOAT_EQ(out.pulse_us[0], 1300.0f);  // 50 % each at zero error
  EXPECT_FLOAT_EQ(out.pulse_us[1], 1300.0f);
  cycle.start_move(0.0f, deg_to_rad(10.0f), 1.0f);
  out = cycle.run(s, 0.02f);
  EXPECT_FLOAT_EQ(out.ref_rad, 0.0f);  // the move's first sample is its start
  for (int k = 0; k < 60; ++k) out = cycle.run(s, 0.02f);
  EXPECT_NEAR(rad_to_deg(out.ref_rad), 10.0f, 1e-4f);
  EXPECT_FALSE(cycle.move_running());
  PulseMap map;
  EXPECT_FLOAT_EQ(out.pulse_us[0], map.pulse_us(out.command.u1_pct));
  EXPECT_FLOAT_EQ(out.pulse_us[1], map.pulse_us(out.command.u2_pct));
}

TEST(ControlCycle, AccelAngleFollowsTheMounting) {
  ControlCycle cycle;
  ImuSample s;
  const float th = deg_to_rad(10.0f);
  s.accel_m_s2[0] = std::sin(th) * kStandardGravity;
  s.accel_m_s2[2] = std::cos(th) * kStandardGravity;
  EXPECT_NEAR(cycle.accel_angle_rad(s), th, 1e-6f);
  cycle.set_level_offset_rad(deg_to_rad(1.0f));
  EXPECT_NEAR(cycle.accel_angle_rad(s), deg_to_rad(9.0f), 1e-6f);
  ImuMounting flipped;
  flipped.along_sign = -1.0f;
  cycle.set_mounting(flipped);
  cycle.set_level_offset_rad(0.0f);
  EXPECT_NEAR(cycle.accel_angle_rad(s), -th, 1e-6f);
}

}  // namespace
}  // namespace fw
