// The adaptive TSK law (control/adaptive_tsk_law.hpp) over the firmware's default model, in
// float and in double: the direct adaptive law's values, its dead zone, leakage and projection,
// the reference regressor's values and projection,
// conditional adaptation at saturation, and no NaN whatever comes in. And the cycle's kind 5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "control/adaptive_tsk_law.hpp"
#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core/params.hpp"

namespace fw {
namespace {

using control::deg_to_rad;

template <typename T>
class AdaptiveTsk : public ::testing::Test {
 public:
  using Engine = BasicTskEngine<T>;
  using Law = control::AdaptiveTskLaw<T, Engine>;
  using Fixed = control::TskLaw<T, Engine>;
  using Settings = control::AdaptiveSettings<T>;

  static Settings settings() {
    Settings a;
    a.gain_pct_per_deg = T(1);
    a.lambda_per_s = T(2);
    a.dead_zone_deg_s = T(0.5);
    a.leakage_per_s = T(0);
    a.lo_pct = T(-5);
    a.hi_pct = T(5);
    a.filter_s = T(0);  // s itself, so one step is the law's textbook value
    a.ff_angle_gain = a.ff_rate_gain = a.ff_accel_gain = T(0);  // its own tests switch it on
    return a;
  }
  static void build(Law& law, const Settings& a) {
    const BasicTskModel<T> m = convert_model<T>(kDefaultModel);
    law.configure(tsk_settings<T>(m), a);
    ASSERT_EQ(build_engine(m, law.engine()), tsk::Status::Ok);
  }
  static void build(Fixed& law) {
    ASSERT_EQ(configure(law, convert_model<T>(kDefaultModel)), tsk::Status::Ok);
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AdaptiveTsk, Scalars, );  // the empty name generator: clang -Wpedantic

TYPED_TEST(AdaptiveTsk, WithoutGainItIsTheFixedLawBitForBit) {
  using T = TypeParam;
  typename TestFixture::Law adaptive;
  typename TestFixture::Settings a = TestFixture::settings();
  a.gain_pct_per_deg = T(0);
  TestFixture::build(adaptive, a);
  typename TestFixture::Fixed fixed;
  TestFixture::build(fixed);
  for (int k = 0; k < 200; ++k) {
    const T measured = deg_to_rad(T(12) * std::sin(T(0.1) * static_cast<T>(k)));
    const auto u = adaptive.update(T(0), measured, T(0.02));
    const auto v = fixed.update(T(0), measured, T(0.02));
    ASSERT_EQ(u.duty_pct[0], v.duty_pct[0]) << k;
    ASSERT_EQ(u.duty_pct[1], v.duty_pct[1]) << k;
    ASSERT_EQ(u.status, v.status) << k;
  }
  EXPECT_EQ(adaptive.adaptation().correction_pct(), T(0));
}

// A constant e = +2° (ė = 0 after the first sample): s = λ·e = 4 deg/s, s_Δ = 3.5 deg/s. The
// paper's partition puts e = 2° at 2/3 in rule 11 (peak 1.5°) and 1/3 in rule 12 (peak 3°), so
// one step moves θ_11 by dt·γ·s_Δ·2/3 and θ_12 by dt·γ·s_Δ/3, and the next output carries
// Σ ξ θ on rotor 1 and takes it from rotor 2.
TYPED_TEST(AdaptiveTsk, MovesTheFiringRulesConsequentsByTheLaw) {
  using T = TypeParam;
  typename TestFixture::Law law;
  TestFixture::build(law, TestFixture::settings());
  typename TestFixture::Fixed fixed;
  TestFixture::build(fixed);
  const T dt = T(0.02), r = deg_to_rad(T(2));
  law.update(r, T(0), dt);  // first sample: ė = 0 as well (no previous sample)
  fixed.update(r, T(0), dt);
  const auto& theta = law.adaptation().consequents();
  const T tol = std::is_same<T, float>::value ? T(1e-5) : T(1e-12);
  const T step = dt * T(1) * T(3.5);
  EXPECT_NEAR(theta[11], step * T(2) / T(3), tol);
  EXPECT_NEAR(theta[12], step / T(3), tol);
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    if (i != 11 && i != 12) {
      EXPECT_EQ(theta[i], T(0)) << i;
    }
  }
  const T theta11 = theta[11], theta12 = theta[12];  // before the step below
  const auto u = law.update(r, T(0), dt);
  const auto v = fixed.update(r, T(0), dt);
  const T c = T(2) / T(3) * theta11 + T(1) / T(3) * theta12;
  EXPECT_NEAR(u.duty_pct[0] - v.duty_pct[0], c, 10 * tol);
  EXPECT_NEAR(v.duty_pct[1] - u.duty_pct[1], c, 10 * tol);
  EXPECT_GT(c, T(0));  // e > 0: more rotor 1, less rotor 2, towards the reference
}

TYPED_TEST(AdaptiveTsk, InsideTheDeadZoneNothingMoves) {
  using T = TypeParam;
  typename TestFixture::Law law;
  TestFixture::build(law, TestFixture::settings());
  // e = 0.2°: s = 0.4 deg/s < s0 = 0.5.
  for (int k = 0; k < 500; ++k) law.update(deg_to_rad(T(0.2)), T(0), T(0.02));
  for (const T t : law.adaptation().consequents()) EXPECT_EQ(t, T(0));
}

// The leakage acts on the firing rules, at their degree: at e = 2° (ξ_11 = 2/3, ξ_12 = 1/3)
// with no gain, θ_i,k+1 = (1 − dt·σ·ξ_i)·θ_i,k while s stays outside the dead zone, and a rule
// that does not fire keeps what it learned.
TYPED_TEST(AdaptiveTsk, LeakagePullsTheFiringConsequentsHomeAtTheirDegree) {
  using T = TypeParam;
  typename TestFixture::Law law;
  typename TestFixture::Settings a = TestFixture::settings();
  TestFixture::build(law, a);
  // e = −2° fires rules 2 and 3, then e = 2° rules 11 and 12 (and ∫e back to 0: no saturation).
  for (int k = 0; k < 20; ++k) law.update(deg_to_rad(T(-2)), T(0), T(0.02));
  for (int k = 0; k < 20; ++k) law.update(deg_to_rad(T(2)), T(0), T(0.02));
  T before[kTskTerms];
  for (std::size_t i = 0; i < kTskTerms; ++i) before[i] = law.adaptation().consequents()[i];
  ASSERT_NE(before[3], T(0));
  ASSERT_NE(before[11], T(0));
  ASSERT_NE(before[12], T(0));
  a.gain_pct_per_deg = T(0);
  a.leakage_per_s = T(1);
  law.set_adaptation(a);
  const T r = deg_to_rad(T(2));
  for (int k = 0; k < 50; ++k) ASSERT_FALSE(law.update(r, T(0), T(0.02)).saturated) << k;
  const T xi[kTskTerms] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, T(2) / T(3), T(1) / T(3), 0, 0};
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    const T want = before[i] * std::pow(T(1) - T(0.02) * xi[i], T(50));
    EXPECT_NEAR(law.adaptation().consequents()[i], want, std::abs(want) * T(1e-4)) << i;
  }
  EXPECT_EQ(law.adaptation().consequents()[3], before[3]);  // not firing: kept
}

// With τ > 0 the dead zone sees s low-passed, s_f,k = s_f,k−1 + dt/(τ + dt)·(s − s_f,k−1): at
// a constant e = 2° (s = 4 deg/s, s0 = 0.5) θ stays put until s_f leaves the dead zone, then
// moves by dt·γ·(s_f − s0)·ξ a step.
TYPED_TEST(AdaptiveTsk, TheDeadZoneSeesTheLowPassOfS) {
  using T = TypeParam;
  const T dt = T(0.02), r = deg_to_rad(T(2)), tau = T(0.5);
  typename TestFixture::Settings a = TestFixture::settings();
  a.filter_s = tau;
  typename TestFixture::Law law;
  TestFixture::build(law, a);
  T s_f = T(0), want = T(0);
  int quiet = 0;
  for (int k = 0; k < 30; ++k) {  // 0.6 s: ∫e stays small enough that no rotor saturates
    ASSERT_FALSE(law.update(r, T(0), dt).saturated) << k;
    s_f += dt / (tau + dt) * (T(4) - s_f);  // s = λ·e: ė = 0 from the first sample on
    if (s_f > T(0.5)) {
      want += dt * (s_f - T(0.5)) * T(2) / T(3);
    } else {
      ++quiet;
      ASSERT_EQ(law.adaptation().consequents()[11], T(0)) << k;
    }
  }
  EXPECT_EQ(quiet, 3);  // 4·(1 − (0.5/0.52)^k) ≤ 0.5 for k ≤ 3
  const T tol = std::is_same<T, float>::value ? T(1e-4) : T(1e-10);
  EXPECT_NEAR(law.adaptation().consequents()[11], want, tol);
  EXPECT_NEAR(law.adaptation().tracking_error_deg_s(), T(4), tol);
}

TYPED_TEST(AdaptiveTsk, NoiseAndHugeErrorsStayInsideTheBoxAndNeverNaN) {
  using T = TypeParam;
  typename TestFixture::Law law;
  typename TestFixture::Settings a = TestFixture::settings();
  a.gain_pct_per_deg = T(50);  // a reckless gain on the raw noisy ė: only the box holds θ
  a.lambda_per_s = T(0);
  TestFixture::build(law, a);
  std::uint32_t lcg = 7;
  auto noise = [&lcg] {
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<T>(lcg >> 8) / T(16777216) - T(0.5);
  };
  bool touched_hi = false, touched_lo = false;
  for (int k = 0; k < 20000; ++k) {
    // e sweeps ±40° (beyond the partition's ±30° range) with 3° of noise on top.
    const T e = T(40) * std::sin(static_cast<T>(k) / T(500)) + T(3) * noise();
    const auto u = law.update(T(0), deg_to_rad(-e), T(0.02));
    for (int j = 0; j < 2; ++j) {
      ASSERT_TRUE(std::isfinite(u.duty_pct[j])) << k;
      ASSERT_GE(u.duty_pct[j], T(0));
      ASSERT_LE(u.duty_pct[j], T(100));
    }
    for (const T t : law.adaptation().consequents()) {
      ASSERT_TRUE(t >= a.lo_pct && t <= a.hi_pct) << k << ": " << t;
      touched_hi = touched_hi || t == a.hi_pct;
      touched_lo = touched_lo || t == a.lo_pct;
    }
  }
  EXPECT_TRUE(touched_hi);  // the box was reached, so it is what held θ
  EXPECT_TRUE(touched_lo);
}

TYPED_TEST(AdaptiveTsk, ANonFiniteSampleFallsBackAndLeavesTheConsequents) {
  using T = TypeParam;
  typename TestFixture::Law law;
  TestFixture::build(law, TestFixture::settings());
  for (int k = 0; k < 10; ++k) law.update(deg_to_rad(T(2)), T(0), T(0.02));
  const T kept = law.adaptation().consequents()[11];
  const T bad[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()};
  for (const T x : bad) {
    const auto u = law.update(T(0), x, T(0.02));
    EXPECT_TRUE(u.fallback);
    EXPECT_EQ(u.duty_pct[0], T(50));  // the model's fallback duties
    EXPECT_EQ(u.duty_pct[1], T(50));
    EXPECT_EQ(law.adaptation().consequents()[11], kept);
  }
  // An absurd period: the step is not finite, θ stays where it was.
  law.update(deg_to_rad(T(2)), T(0), std::numeric_limits<T>::max());
  for (const T t : law.adaptation().consequents()) EXPECT_TRUE(std::isfinite(t));
}

// Conditional adaptation: rotor 1 pinned above 100 % by a large positive error, s > 0 would
// push it further; θ stays. The same error with the box open below lets a negative s move it.
TYPED_TEST(AdaptiveTsk, DoesNotWindUpIntoSaturation) {
  using T = TypeParam;
  typename TestFixture::Law law;
  TestFixture::build(law, TestFixture::settings());
  for (int k = 0; k < 100; ++k) {
    const auto u = law.update(deg_to_rad(T(25)), T(0), T(0.02));
    ASSERT_TRUE(u.saturated);
    ASSERT_GT(u.raw_duty_pct[0], T(100));
  }
  for (const T t : law.adaptation().consequents()) EXPECT_EQ(t, T(0));
}

// The reference regressor φ = (r, ṙ, r̈), with e = r (θ̂ = 0) and s itself (τ = 0). First
// sample: φ = (2, 0, 0), s = λ·e = 4, s_Δ = 3.5, so only w_r moves, by dt·γ_r·2·3.5. Second,
// r = 2.2°: ṙ = 10 deg/s, r̈ = 500 deg/s² clamped to its bound of 100, ė = 10 deg/s, s = 14.4,
// s_Δ = 13.9; each weight moves by dt·γ_k·φ_k·s_Δ, and the next output carries w·φ.
TYPED_TEST(AdaptiveTsk, TheReferenceRegressorMovesItsWeightsByTheLaw) {
  using T = TypeParam;
  typename TestFixture::Law law;
  typename TestFixture::Settings a = TestFixture::settings();
  a.gain_pct_per_deg = T(0);  // θ stays 0: the correction is the feedforward alone
  a.ff_angle_gain = T(0.01);
  a.ff_rate_gain = T(0.001);
  a.ff_accel_gain = T(0.0001);
  TestFixture::build(law, a);
  const T dt = T(0.02), tol = std::is_same<T, float>::value ? T(1e-6) : T(1e-12);
  const auto& w = law.adaptation().feedforward();
  law.update(deg_to_rad(T(2)), T(0), dt);
  EXPECT_NEAR(w[0], dt * T(0.01) * T(2) * T(3.5), tol);
  EXPECT_EQ(w[1], T(0));
  EXPECT_EQ(w[2], T(0));
  const T w0 = w[0];
  law.update(deg_to_rad(T(2.2)), T(0), dt);
  const auto& phi = law.fixed_law().reference().regressor();
  EXPECT_NEAR(phi[1], T(10), T(1e3) * tol);
  EXPECT_EQ(phi[2], T(100));
  EXPECT_NEAR(w[0], w0 + dt * T(0.01) * T(2.2) * T(13.9), T(1e2) * tol);
  EXPECT_NEAR(w[1], dt * T(0.001) * T(10) * T(13.9), T(1e2) * tol);
  EXPECT_NEAR(w[2], dt * T(0.0001) * T(100) * T(13.9), T(1e2) * tol);
  const T c = w[0] * phi[0] + w[1] * phi[1] + w[2] * phi[2];
  const T kept[3] = {w[0], w[1], w[2]};      // the output at k uses w_k
  law.update(deg_to_rad(T(2.2)), T(0), dt);  // ṙ = 0, r̈ = −100: φ moved, w·φ with it
  const T c_next = kept[0] * T(2.2) + kept[1] * T(0) + kept[2] * T(-100);
  EXPECT_GT(c, T(0));
  EXPECT_LT(c_next, T(0));
  EXPECT_NEAR(law.adaptation().correction_pct(), c_next, T(1e3) * tol);
}

// Reckless regressor gains on a reference that swings ±20° and jumps by 10°, and a noisy bar: every
// weight stays inside its projection, box / φ's bound, the share w_k·φ_k inside the box, and
// no output is NaN.
TYPED_TEST(AdaptiveTsk, TheReferenceRegressorStaysInsideItsProjection) {
  using T = TypeParam;
  typename TestFixture::Law law;
  typename TestFixture::Settings a = TestFixture::settings();
  a.ff_angle_gain = a.ff_rate_gain = a.ff_accel_gain = T(1e3);
  TestFixture::build(law, a);
  const T bound[3] = {T(30), T(60), T(100)};
  std::uint32_t lcg = 11;
  auto noise = [&lcg] {
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<T>(lcg >> 8) / T(16777216) - T(0.5);
  };
  bool touched[3] = {false, false, false};
  for (int k = 0; k < 20000; ++k) {
    const T r = T(20) * std::sin(static_cast<T>(k) / T(50)) + ((k / 300) % 2 == 0 ? T(10) : T(0));
    const auto u = law.update(deg_to_rad(r), deg_to_rad(T(5) * noise()), T(0.02));
    for (int j = 0; j < 2; ++j) ASSERT_TRUE(std::isfinite(u.duty_pct[j])) << k;
    for (int i = 0; i < 3; ++i) {
      const T w = law.adaptation().feedforward()[i];
      ASSERT_TRUE(w >= a.lo_pct / bound[i] && w <= a.hi_pct / bound[i]) << k << ": " << w;
      ASSERT_LE(std::abs(w * law.fixed_law().reference().regressor()[i]),
                a.hi_pct * (T(1) + T(1e-6)));
      touched[i] = touched[i] || std::abs(w) == a.hi_pct / bound[i];
    }
  }
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(touched[i]) << i;  // the projection held them
}

struct SettingsRow {
  const char* what;
  float gain, lambda, dead_zone, leakage, lo, hi;
  bool valid;
};

TEST(AdaptiveSettings, RefusesWhatCouldRunAway) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const SettingsRow rows[] = {
      {"the defaults", 1.0f, 2.0f, 3.0f, 1.0f, -15.0f, 15.0f, true},
      {"no adaptation", 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, true},
      {"negative gain", -1.0f, 2.0f, 3.0f, 1.0f, -15.0f, 15.0f, false},
      {"NaN gain", nan, 2.0f, 3.0f, 1.0f, -15.0f, 15.0f, false},
      {"negative lambda", 1.0f, -2.0f, 3.0f, 1.0f, -15.0f, 15.0f, false},
      {"negative dead zone", 1.0f, 2.0f, -3.0f, 1.0f, -15.0f, 15.0f, false},
      {"negative leakage", 1.0f, 2.0f, 3.0f, -1.0f, -15.0f, 15.0f, false},
      {"box above 0", 1.0f, 2.0f, 3.0f, 1.0f, 1.0f, 15.0f, false},
      {"box below 0", 1.0f, 2.0f, 3.0f, 1.0f, -15.0f, -1.0f, false},
      {"box wider than the window", 1.0f, 2.0f, 3.0f, 1.0f, -150.0f, 15.0f, false},
      {"NaN bound", 1.0f, 2.0f, 3.0f, 1.0f, -15.0f, nan, false},
  };
  for (const SettingsRow& r : rows) {
    const control::AdaptiveSettings<float> a{r.gain, r.lambda, r.dead_zone, r.leakage, r.lo, r.hi};
    EXPECT_EQ(control::valid(a), r.valid) << r.what;
  }
  const float ff_rows[][3] = {{-1.0f, 0.0f, 0.0f}, {0.0f, nan, 0.0f}, {0.0f, 0.0f, 2e3f}};
  for (const auto& g : ff_rows) {
    control::AdaptiveSettings<float> a;
    a.ff_angle_gain = g[0];
    a.ff_rate_gain = g[1];
    a.ff_accel_gain = g[2];
    EXPECT_FALSE(control::valid(a)) << g[0] << " " << g[1] << " " << g[2];
  }
}

TEST(AdaptiveTskCycle, TheParametersDefaultsAreTheLawsDefaults) {
  // The QEMU measurement flies the law's defaults; the firmware boots with its `ad_` defaults.
  const control::AdaptiveSettings<float> p = adaptive_settings(Params{}), law{};
  EXPECT_EQ(p.gain_pct_per_deg, law.gain_pct_per_deg);
  EXPECT_EQ(p.lambda_per_s, law.lambda_per_s);
  EXPECT_EQ(p.dead_zone_deg_s, law.dead_zone_deg_s);
  EXPECT_EQ(p.leakage_per_s, law.leakage_per_s);
  EXPECT_EQ(p.lo_pct, law.lo_pct);
  EXPECT_EQ(p.hi_pct, law.hi_pct);
  EXPECT_EQ(p.filter_s, law.filter_s);
  EXPECT_EQ(p.ff_angle_gain, law.ff_angle_gain);
  EXPECT_EQ(p.ff_rate_gain, law.ff_rate_gain);
  EXPECT_EQ(p.ff_accel_gain, law.ff_accel_gain);
}

TEST(AdaptiveTskCycle, KindFiveFliesTheAdaptiveLawAndAnInvalidOneCannotArm) {
  ControlCycle cycle;
  TskEngine engine;
  ASSERT_EQ(cycle.configure(kDefaultModel, engine), tsk::Status::Ok);
  Params p;
  ASSERT_EQ(set_param(p, "ctrl", 5.0f, false), Result::Ok);
  cycle.select(static_cast<ControllerKind>(static_cast<int>(p.controller)));
  EXPECT_EQ(cycle.controller(), ControllerKind::AdaptiveTsk);
  cycle.set_adaptation(adaptive_settings(p));
  EXPECT_TRUE(cycle.controller_valid());
  EXPECT_EQ(set_param(p, "ad_lo_pct", 1.0f, false), Result::OutOfRange);  // the box holds 0
  EXPECT_EQ(set_param(p, "ad_hi_pct", -1.0f, false), Result::OutOfRange);
  control::AdaptiveSettings<float> bad = adaptive_settings(p);
  bad.gain_pct_per_deg = -1.0f;
  cycle.set_adaptation(bad);
  EXPECT_FALSE(cycle.controller_valid());
  // The gap in the kinds: a value the cycle does not fly is never valid, so it cannot arm.
  cycle.select(static_cast<ControllerKind>(4));
  EXPECT_FALSE(cycle.controller_valid());
}

TEST(AdaptiveTskCycle, AdaptsOnACycleWhileTheTskKindDoesNot) {
  ImuSample level;
  level.accel_m_s2[2] = control::kGravity_m_s2<float>;
  for (const ControllerKind kind : {ControllerKind::Tsk, ControllerKind::AdaptiveTsk}) {
    ControlCycle cycle;
    TskEngine engine;
    ASSERT_EQ(cycle.configure(kDefaultModel, engine), tsk::Status::Ok);
    cycle.set_adaptation(adaptive_settings(Params{}));
    cycle.select(kind);
    // Bar level, reference 3°: e = +3°, s = λ·e = 6 deg/s, beyond the default dead zone.
    cycle.hold(deg_to_rad(3.0f));
    for (int k = 0; k < 10; ++k) cycle.run(level, 0.02f);
    float sum = 0.0f;
    for (const float t : cycle.adaptation().consequents()) sum += t;
    if (kind == ControllerKind::AdaptiveTsk) {
      EXPECT_GT(sum, 0.0f);
    } else {
      EXPECT_EQ(sum, 0.0f);
    }
    cycle.reset_law();
    for (const float t : cycle.adaptation().consequents()) EXPECT_EQ(t, 0.0f);
  }
}

}  // namespace
}  // namespace fw
