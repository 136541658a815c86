// The portable control cycle's parts: estimator, trajectory, pulse map, the two laws.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core/params.hpp"
#include "paper_shaped_model.hpp"

namespace fw {
namespace {

using control::deg_to_rad;
using control::rad_to_deg;
using ComplementaryFilter = control::ComplementaryFilter<float>;
using PulseMap = control::PulseMap<float>;
using TskLaw = control::TskLaw<float, TskEngine>;
constexpr float kStandardGravity = control::kGravity_m_s2<float>;
using LawOutput = control::LawOutput<float>;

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

TEST(Trajectory, ParabolicMoveHitsItsKeyPointsOnTheCycleClock) {
  control::Move<float> t;
  t.start(-10.0f, 10.0f, 1.6f);
  const float dt = 0.1f;  // 16 cycles: tau = k/16
  float r[17];
  for (float& x : r) x = t.next(dt);
  EXPECT_FLOAT_EQ(r[0], -10.0f);
  EXPECT_NEAR(r[4], -10.0f + 2.0f * 20.0f * 0.0625f, 1e-5f);  // tau = 1/4
  EXPECT_NEAR(r[8], 0.0f, 1e-5f);                             // midpoint
  EXPECT_NEAR(r[12], 10.0f - 2.0f * 20.0f * 0.0625f, 1e-5f);
  EXPECT_FLOAT_EQ(r[16], 10.0f);  // t = tf ends the move
  EXPECT_FALSE(t.running());
  EXPECT_FLOAT_EQ(t.next(dt), 10.0f);  // holds afterwards
}

TEST(Trajectory, ZeroDurationIsAStep) {
  control::Move<float> t;
  t.start(0.0f, 5.0f, 0.0f);
  EXPECT_FLOAT_EQ(t.next(0.02f), 5.0f);
  EXPECT_FALSE(t.running());
}

TEST(PulseMap, MapsEachRotorAroundItsBaseInFloat) {
  PulseMap m;  // the simulator's default mapping: base 1300 µs, authority 40 µs
  m.base_us[1] = 1310.0f;
  EXPECT_FLOAT_EQ(m.pulse_us(0, 50.0f), 1300.0f);  // the base pulse
  EXPECT_FLOAT_EQ(m.pulse_us(1, 50.0f), 1310.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(0, 0.0f), 1260.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(1, 100.0f), 1350.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(0, 500.0f), 1340.0f);
  EXPECT_FLOAT_EQ(m.pulse_us(1, std::nanf("")), 1270.0f);
}

TEST(TskLaw, EvaluatesAnErrorOnlyModelLikeTheLibrary) {
  TskLaw law;
  ASSERT_EQ(configure(law, kPaperShapedModel), tsk::Status::Ok);
  paper_shaped::Fast<float> reference;  // the same system built by the library's own helper
  ASSERT_EQ(paper_shaped::build(reference), tsk::Status::Ok);
  for (float e_deg = -29.5f; e_deg <= 29.5f; e_deg += 0.25f) {
    const LawOutput c = law.update(deg_to_rad(e_deg), 0.0f, 0.02f);
    float u[2];
    ASSERT_EQ(reference.evaluate(e_deg, u), tsk::Status::Ok);
    EXPECT_EQ(c.status, 0);
    // The law clamps to the command window [0, 100] %.
    EXPECT_NEAR(c.duty_pct[0], control::clamp(u[0], 0.0f, 100.0f), 1e-3f) << e_deg;
    EXPECT_NEAR(c.duty_pct[1], control::clamp(u[1], 0.0f, 100.0f), 1e-3f) << e_deg;
  }
  // Beyond the input range the error is clamped, not extrapolated.
  EXPECT_NEAR(law.update(deg_to_rad(80.0f), 0.0f, 0.02f).duty_pct[0],
              law.update(deg_to_rad(30.0f), 0.0f, 0.02f).duty_pct[0], 1e-4f);
  // NaN estimate: the engine's fallback, flagged.
  const LawOutput bad = law.update(0.0f, std::nanf(""), 0.02f);
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(std::isfinite(bad.duty_pct[0]));
}

TEST(TskLaw, DefaultModelHoversAndAddsRateAndIntegralTerms) {
  TskLaw law;
  ASSERT_EQ(configure(law, kDefaultModel), tsk::Status::Ok);
  const auto& z = kDefaultModel.rule[7];     // Z, alone at e = 0
  const auto& sp = kDefaultModel.rule[9];    // SP, alone at its peak e = 0.5°
  const auto& msp = kDefaultModel.rule[10];  // MSP, peak at 1°
  ASSERT_FLOAT_EQ(kDefaultModel.peak_deg[9], 0.5f);
  ASSERT_FLOAT_EQ(kDefaultModel.peak_deg[10], 1.0f);
  const LawOutput level = law.update(0.0f, 0.0f, 0.02f);
  EXPECT_NEAR(level.duty_pct[0], z[0].offset_pct, 1e-4f);
  EXPECT_NEAR(level.duty_pct[1], z[1].offset_pct, 1e-4f);
  // A constant 0.5° error: SP's line on each rotor, plus the integral term of one sample.
  law.reset();
  LawOutput c = law.update(deg_to_rad(0.5f), 0.0f, 0.02f);
  EXPECT_NEAR(
      c.duty_pct[0],
      sp[0].offset_pct + sp[0].error_pct_per_deg * 0.5f + sp[0].integral_pct_per_deg_s * 0.01f,
      1e-3f);
  EXPECT_NEAR(
      c.duty_pct[1],
      sp[1].offset_pct + sp[1].error_pct_per_deg * 0.5f + sp[1].integral_pct_per_deg_s * 0.01f,
      1e-3f);
  c = law.update(deg_to_rad(0.5f), 0.0f, 0.02f);
  EXPECT_NEAR(law.signals().integral, 0.02f, 1e-6f);
  // e = 0.6° lies between SP and MSP (degrees 0.8 and 0.2), growing 0.1° per sample: ė = 5 °/s.
  c = law.update(deg_to_rad(0.6f), 0.0f, 0.02f);
  EXPECT_NEAR(law.signals().rate, 5.0f, 1e-3f);
  const float curve = 0.8f * (sp[0].offset_pct + sp[0].error_pct_per_deg * 0.6f) +
                      0.2f * (msp[0].offset_pct + msp[0].error_pct_per_deg * 0.6f);
  EXPECT_NEAR(c.duty_pct[0],
              curve + sp[0].rate_pct_per_deg_s * 5.0f +
                  sp[0].integral_pct_per_deg_s * law.signals().integral,
              2e-3f);
}

TEST(TskLaw, ClampsToTheWindowAndFreezesTheIntegralWhileSaturated) {
  TskLaw law;
  ASSERT_EQ(configure(law, kDefaultModel), tsk::Status::Ok);
  LawOutput c{};
  for (int k = 0; k < 10; ++k) c = law.update(deg_to_rad(20.0f), 0.0f, 0.02f);
  EXPECT_FLOAT_EQ(c.duty_pct[0], 100.0f);
  EXPECT_FLOAT_EQ(c.duty_pct[1], 0.0f);
  // Only the first sample integrated (the outputs were not yet known to saturate).
  EXPECT_NEAR(law.signals().integral, 20.0f * 0.02f, 1e-5f);
}

TEST(TskLaw, AnInvalidModelIsRefused) {
  TskModel m = kDefaultModel;
  m.peak_deg[3] = m.peak_deg[10];  // breaks the left-to-right order
  TskLaw law;
  EXPECT_NE(configure(law, m), tsk::Status::Ok);
  EXPECT_FALSE(law.valid());
}

TEST(ControlCycle, FliesTheSimulatorsPidFromTheRunTimeParameters) {
  Params p;  // the defaults: 6 µs/°, 3 µs/(°·s), 1.2 µs·s/°, derivative on e, no filter
  ControlCycle cycle;
  cycle.set_pid(pid_params(p));
  cycle.select(ControllerKind::Pid);
  ASSERT_TRUE(cycle.controller_valid());
  ImuSample s;
  s.accel_m_s2[2] = kStandardGravity;  // level: θ̂ = 0
  cycle.hold(deg_to_rad(2.0f));
  // First sample: P = 6·2 = 12 µs, I = 3·(2·0.02) = 0.12 µs, no D yet; 1.25 %/µs (50 % over
  // the 40 µs authority).
  CycleOutput out = cycle.run(s, 0.02f);
  EXPECT_NEAR(out.command.duty_pct[0], 50.0f + 12.12f * 1.25f, 1e-3f);
  EXPECT_NEAR(out.command.duty_pct[1], 50.0f - 12.12f * 1.25f, 1e-3f);
  // The same error again: D stays 0 (derivative on a constant e), I grows by 0.12 µs.
  out = cycle.run(s, 0.02f);
  EXPECT_NEAR(out.command.duty_pct[0], 50.0f + 12.24f * 1.25f, 1e-3f);
  // A large error saturates at the authority, not at ±limit_us (±40 µs fits inside ±300 µs).
  cycle.hold(deg_to_rad(20.0f));
  out = cycle.run(s, 0.02f);
  EXPECT_FLOAT_EQ(out.command.duty_pct[0], 100.0f);
  EXPECT_FLOAT_EQ(out.command.duty_pct[1], 0.0f);
  EXPECT_FLOAT_EQ(out.pulse_us[0], 1340.0f);
  EXPECT_EQ(out.command.status, 0);
}

TEST(ControlCycle, PidParametersMapKeyForKey) {
  Params p;
  ASSERT_EQ(set_param(p, "kp", 3.3f, false), Result::Ok);
  ASSERT_EQ(set_param(p, "pid_filter_s", 0.02f, false), Result::Ok);
  ASSERT_EQ(set_param(p, "pid_antiwindup", 1.0f, false), Result::Ok);
  ASSERT_EQ(set_param(p, "pid_d_on", 1.0f, false), Result::Ok);
  ASSERT_EQ(set_param(p, "pid_base1_pct", 60.0f, false), Result::Ok);
  EXPECT_EQ(set_param(p, "pid_antiwindup", 1.5f, false), Result::OutOfRange);
  const control::PidParams<float> q = pid_params(p);
  EXPECT_EQ(q.kp_us_per_deg, 3.3f);
  EXPECT_EQ(q.ki_us_per_deg_s, 3.0f);
  EXPECT_EQ(q.kd_us_s_per_deg, 1.2f);
  EXPECT_EQ(q.rate_filter_s, 0.02f);
  EXPECT_EQ(q.antiwindup, control::AntiWindup::BackCalculation);
  EXPECT_EQ(q.derivative_on, control::DerivativeOn::Measurement);
  EXPECT_EQ(q.base_duty_pct[0], 60.0f);
  EXPECT_EQ(q.base_duty_pct[1], 50.0f);
  EXPECT_EQ(q.limit_us, 300.0f);
  EXPECT_EQ(q.integral_limit_deg_s, 30.0f);
}

TEST(ControlCycle, RunsEstimatorReferenceLawAndPulses) {
  ControlCycle cycle;
  TskEngine engine;
  ASSERT_EQ(cycle.configure(kDefaultModel, engine), tsk::Status::Ok);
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
  EXPECT_FLOAT_EQ(out.pulse_us[0], map.pulse_us(0, out.command.duty_pct[0]));
  EXPECT_FLOAT_EQ(out.pulse_us[1], map.pulse_us(1, out.command.duty_pct[1]));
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
