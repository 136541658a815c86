// The control cycle with its TSK engine in Q16.16 (the generated fixed-point form of the
// paper's design) against the same cycle in double: same IMU samples, same move, the rotor
// commands within the stated bound of the weighted average, 0.01 duty-%.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control_cycle.hpp"
#include "core/models/paper_tsk_model.hpp"
#include "core/models/paper_tsk_q16_model.hpp"
#include "fixed_error_bound.hpp"

namespace fw {
namespace {

// The bar swinging ±20° at 0.5 Hz, sampled at 50 Hz, as the sensor would report it.
ImuSample swing(int k) {
  const float w = 3.14159265f;  // rad/s
  const float t = 0.02f * static_cast<float>(k);
  const float th = control::deg_to_rad(20.0f) * std::sin(w * t);
  ImuSample s;
  s.accel_m_s2[0] = std::sin(th) * control::kGravity_m_s2<float>;
  s.accel_m_s2[2] = std::cos(th) * control::kGravity_m_s2<float>;
  s.gyro_rad_s[1] =
      -control::deg_to_rad(20.0f) * w * std::cos(w * t);  // default mounting: θ' = -g_y
  return s;
}

TEST(FixedPointCycle, GeneratedModelIsThePaperDesignInQ16) {
  // The generator rounds the design's doubles, the conversion the header's floats: both land
  // on the same Q16.16 numbers or one LSB apart.
  const BasicTskModel<tsk::q16_16> converted = convert_model<tsk::q16_16>(kPaperTskModel);
  const BasicTskModel<tsk::q16_16>& generated = kPaperTskQ16Model;
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    EXPECT_EQ(generated.peak_deg[i], converted.peak_deg[i]);
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      EXPECT_LE(
          std::abs(generated.rule[i][j].offset_pct.raw() - converted.rule[i][j].offset_pct.raw()),
          1);
      EXPECT_LE(std::abs(generated.rule[i][j].error_pct_per_deg.raw() -
                         converted.rule[i][j].error_pct_per_deg.raw()),
                1);
    }
  }
}

// The engine alone, every Q16.16 input of ±30°: the rotors' offset + a_e·e outputs within the
// derived bound of the weighted average (docs/tsk.md), and that bound within 0.01 duty-%.
TEST(FixedPointCycle, EngineWithinDerivedBoundOnThePaperDesign) {
  BasicTskEngine<double> exact;
  BasicTskEngine<tsk::q16_16> fixed;
  ASSERT_EQ(build_engine(convert_model<double>(kPaperTskModel), exact), tsk::Status::Ok);
  ASSERT_EQ(build_engine(kPaperTskQ16Model, fixed), tsk::Status::Ok);
  double worst = 0.0, worst_bound = 0.0;
  for (std::int32_t r = -30 * 65536; r <= 30 * 65536; r += 13) {
    const tsk::q16_16 x = tsk::q16_16::from_raw(r);
    double ud[kTskOutputs];
    tsk::q16_16 uf[kTskOutputs];
    ASSERT_EQ(exact.evaluate(x.to_double(), ud), tsk::Status::Ok);
    ASSERT_EQ(fixed.evaluate(x, uf), tsk::Status::Ok);
    for (tsk::Index o = 0; o < kTskRotors; ++o) {
      const double bound = fixed_error_bound::partition(exact, x.to_double(), o);
      const double err = std::fabs(uf[o].to_double() - ud[o]);
      ASSERT_LE(err, bound) << "e = " << x.to_double() << ", rotor " << o + 1;
      worst = std::fmax(worst, err);
      worst_bound = std::fmax(worst_bound, bound);
    }
  }
  EXPECT_LE(worst_bound, 0.01);  // duty-%
  EXPECT_GT(worst, 0.0);
}

TEST(FixedPointCycle, CommandsTrackTheDoubleCycle) {
  BasicControlCycle<tsk::q16_16> fixed;
  BasicControlCycle<double> exact;
  BasicTskEngine<tsk::q16_16> fixed_engine;
  BasicTskEngine<double> exact_engine;
  ASSERT_EQ(fixed.configure(kPaperTskQ16Model, fixed_engine), tsk::Status::Ok);
  ASSERT_EQ(exact.configure(convert_model<double>(kPaperTskModel), exact_engine), tsk::Status::Ok);
  double worst = 0.0;
  int compared = 0;
  for (int k = 0; k < 850; ++k) {  // 17 s: ten moves of 1.7 s
    if (k % 85 == 0) {
      fixed.start_move(control::deg_to_rad(-10.0f), control::deg_to_rad(10.0f), 1.7f);
      exact.start_move(control::deg_to_rad(-10.0f), control::deg_to_rad(10.0f), 1.7f);
    }
    const ImuSample s = swing(k);
    const CycleOutput a = fixed.run(s, 0.02f);
    const CycleOutput b = exact.run(s, 0.02f);
    ASSERT_EQ(a.command.status, b.command.status) << "cycle " << k;
    ASSERT_EQ(a.theta_rad, b.theta_rad);  // the estimator is float in both
    worst = std::fmax(
        worst, std::fabs(static_cast<double>(a.command.duty_pct[0] - b.command.duty_pct[0])));
    worst = std::fmax(
        worst, std::fabs(static_cast<double>(a.command.duty_pct[1] - b.command.duty_pct[1])));
    ++compared;
  }
  EXPECT_EQ(compared, 850);
  EXPECT_LE(worst, 0.01) << "largest |q16_16 - double| of a rotor command, duty-%";
  EXPECT_GT(worst, 0.0);
}

// A non-finite sample never reaches the law: the estimator keeps its last finite angle and
// says so (the supervisor trips on it); the law itself falls back on a non-finite angle.
TEST(FixedPointCycle, NonFiniteSampleStopsAtTheEstimatorAndTheLawFallsBack) {
  BasicControlCycle<tsk::q16_16> fixed;
  BasicTskEngine<tsk::q16_16> engine;
  ASSERT_EQ(fixed.configure(kPaperTskQ16Model, engine), tsk::Status::Ok);
  ImuSample s;
  s.accel_m_s2[0] = std::nanf("");
  s.accel_m_s2[2] = control::kGravity_m_s2<float>;
  const CycleOutput out = fixed.run(s, 0.02f);
  EXPECT_FALSE(out.estimate_valid);
  EXPECT_TRUE(std::isfinite(out.theta_rad));
  EXPECT_TRUE(std::isfinite(out.command.duty_pct[0]));
  EXPECT_TRUE(std::isfinite(out.command.duty_pct[1]));

  control::TskLaw<float, BasicTskEngine<tsk::q16_16>> law;
  ASSERT_EQ(configure(law, kPaperTskQ16Model), tsk::Status::Ok);
  const control::LawOutput<float> c = law.update(0.0f, std::nanf(""), 0.02f);
  EXPECT_EQ(c.status, static_cast<std::uint8_t>(tsk::Status::NonFiniteInput));
  EXPECT_TRUE(c.fallback);
  EXPECT_EQ(c.duty_pct[0], 50.0f);
  EXPECT_EQ(c.duty_pct[1], 50.0f);
}

}  // namespace
}  // namespace fw
