// The reference feedforward (control/reference_feedforward.hpp) in float and double: the
// regressor's values on a parabolic move, the TSK law's output moved by exactly w·φ (rotor 1
// up, rotor 2 down) and untouched at w = 0, and the adaptive TSK adapting on top of the fixed
// weights: with its gains at 0 it is the fixed law with the same feedforward, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <type_traits>

#include "control/adaptive_tsk_law.hpp"
#include "control/reference_feedforward.hpp"
#include "control/trajectory.hpp"
#include "core/control_cycle.hpp"
#include "core/default_model.hpp"

namespace fw {
namespace {

using control::deg_to_rad;

template <typename T>
class ReferenceFeedforward : public ::testing::Test {
 public:
  using Fixed = control::TskLaw<T, BasicTskEngine<T>>;
  using Adaptive = control::AdaptiveTskLaw<T, BasicTskEngine<T>>;

  static void build(Fixed& law, const T (&w)[3]) {
    ASSERT_EQ(configure(law, convert_model<T>(kDefaultModel)), tsk::Status::Ok);
    law.set_feedforward(w);
  }
  // The -10 → 10° move of 1.7 s (starting at 0.2 s), and a bar that lags it with some ripple.
  static T reference_deg(int k, T dt) {
    const T t = static_cast<T>(k) * dt;
    return control::move_position(control::MoveShape::Parabolic, T(-10), T(10), T(1.7), t - T(0.2));
  }
  static T measured_deg(int k, T dt) {
    const T t = static_cast<T>(k) * dt;
    return reference_deg(k, dt) - T(1.5) * std::sin(T(3) * t);
  }
  // Two laws flown on that move and bar give the same duties, bit for bit.
  template <typename A, typename B>
  static void expect_same_duties(A& a, B& b) {
    const T dt = T(0.01);
    for (int k = 0; k < 250; ++k) {
      const T r = deg_to_rad(reference_deg(k, dt));
      const T y = deg_to_rad(measured_deg(k, dt));
      const auto u = a.update(r, y, dt);
      const auto v = b.update(r, y, dt);
      ASSERT_EQ(u.duty_pct[0], v.duty_pct[0]) << k;
      ASSERT_EQ(u.duty_pct[1], v.duty_pct[1]) << k;
    }
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ReferenceFeedforward, Scalars, );  // the empty name generator: clang -Wpedantic

// r = 2·Δ·(t/tf)² on the move's first half: the backward differences give ṙ = (r_k − r_{k−1})/dt
// and r̈ = 4Δ/tf² once two samples lie inside the parabola; the first sample after a reset
// has ṙ = r̈ = 0, and a step of the reference is one clamped sample.
TYPED_TEST(ReferenceFeedforward, TheRegressorIsTheReferencesBackwardDifferences) {
  using T = TypeParam;
  control::ReferenceRegressor<T> reg;
  const T dt = T(0.01), tol = std::is_same<T, float>::value ? T(2e-2) : T(1e-9);
  const auto r = [](T t) { return T(2) * T(20) * (t / T(1.7)) * (t / T(1.7)) - T(10); };
  reg.update(r(T(0)), dt);
  EXPECT_EQ(reg.regressor()[1], T(0));
  EXPECT_EQ(reg.regressor()[2], T(0));
  for (int k = 1; k <= 50; ++k) reg.update(r(static_cast<T>(k) * dt), dt);
  const T t = T(50) * dt;
  EXPECT_NEAR(reg.regressor()[0], r(t), tol);
  EXPECT_NEAR(reg.regressor()[1], (r(t) - r(t - dt)) / dt, tol);
  EXPECT_NEAR(reg.regressor()[2], T(4) * T(20) / (T(1.7) * T(1.7)), tol);
  reg.update(T(40), dt);  // a 36° jump: every term at its bound
  EXPECT_EQ(reg.regressor()[0], T(30));
  EXPECT_EQ(reg.regressor()[1], T(60));
  EXPECT_EQ(reg.regressor()[2], T(100));
  reg.update(std::numeric_limits<T>::quiet_NaN(), dt);  // ignored: φ stays finite
  EXPECT_EQ(reg.regressor()[0], T(30));
  reg.reset();
  reg.update(T(5), dt);
  EXPECT_EQ(reg.regressor()[0], T(5));
  EXPECT_EQ(reg.regressor()[1], T(0));
}

// Each weight alone and all three: the raw duties differ from the law without feedforward by
// +w·φ on rotor 1 and −w·φ on rotor 2 at every sample, φ being the law's own regressor. The
// law's memory (∫e, anti-windup) sees the feedforward, so the comparison runs on a bar the two
// laws see alike and far from saturation.
TYPED_TEST(ReferenceFeedforward, TheLawAddsWTimesPhiDifferentially) {
  using T = TypeParam;
  struct Case {
    const char* name;
    T w[3];
  };
  const Case cases[] = {{"angle", {T(0.2), T(0), T(0)}},
                        {"rate", {T(0), T(0.15), T(0)}},
                        {"acceleration", {T(0), T(0), T(0.02)}},
                        {"all three", {T(-0.1), T(0.15), T(0.02)}}};
  const T dt = T(0.01), tol = std::is_same<T, float>::value ? T(1e-4) : T(1e-11);
  for (const Case& c : cases) {
    typename TestFixture::Fixed with, without;
    TestFixture::build(with, c.w);
    const T zero[3] = {T(0), T(0), T(0)};
    TestFixture::build(without, zero);
    T largest = T(0);
    for (int k = 0; k < 250; ++k) {
      const T r = deg_to_rad(TestFixture::reference_deg(k, dt));
      const T y = deg_to_rad(TestFixture::measured_deg(k, dt));
      const auto u = with.update(r, y, dt);
      const auto v = without.update(r, y, dt);
      const T ff = control::feedforward(c.w, with.reference().regressor());
      ASSERT_NEAR(u.raw_duty_pct[0] - v.raw_duty_pct[0], ff, tol) << c.name << ", sample " << k;
      ASSERT_NEAR(v.raw_duty_pct[1] - u.raw_duty_pct[1], ff, tol) << c.name << ", sample " << k;
      ASSERT_FALSE(u.saturated) << c.name << ", sample " << k;
      largest = std::fmax(largest, std::fabs(ff));
    }
    EXPECT_GT(largest, T(0.5)) << c.name << ": the move exercises the term";
  }
}

TYPED_TEST(ReferenceFeedforward, AtZeroWeightsTheLawIsUntouchedBitForBit) {
  using T = TypeParam;
  typename TestFixture::Fixed law;
  const T zero[3] = {T(0), T(0), T(0)};
  TestFixture::build(law, zero);
  typename TestFixture::Fixed plain;  // configured from the model alone
  ASSERT_EQ(configure(plain, convert_model<T>(kDefaultModel)), tsk::Status::Ok);
  TestFixture::expect_same_duties(law, plain);
}

// The adaptive law's weights start where the fixed law's are: with every adaptation gain at 0
// it flies the fixed law with the same feedforward, and with the regressor's gains on, its
// correction is Σξθ plus its adapted w·φ on the same φ.
TYPED_TEST(ReferenceFeedforward, TheAdaptiveTskAdaptsOnTopOfTheFixedWeights) {
  using T = TypeParam;
  const T w[3] = {T(-0.1), T(0.15), T(0.02)};
  typename TestFixture::Fixed fixed;
  TestFixture::build(fixed, w);
  typename TestFixture::Adaptive adaptive;
  control::AdaptiveSettings<T> a;
  a.gain_pct_per_deg = a.ff_angle_gain = a.ff_rate_gain = a.ff_accel_gain = T(0);
  adaptive.configure(fixed.settings(), a);
  adaptive.engine() = fixed.engine();
  TestFixture::expect_same_duties(adaptive, fixed);
  const T dt = T(0.01);
  a.ff_rate_gain = T(0.005);
  adaptive.set_adaptation(a);
  for (int k = 250; k < 400; ++k) {
    adaptive.update(deg_to_rad(TestFixture::reference_deg(k - 250, dt)),
                    deg_to_rad(TestFixture::measured_deg(k - 250, dt)), dt);
  }
  const auto& ad = adaptive.adaptation();
  EXPECT_NE(ad.feedforward()[1], T(0));  // w_v moved off the fixed weight
  EXPECT_EQ(ad.feedforward()[0], T(0));
  EXPECT_NEAR(adaptive.fixed_law().settings().feedforward[1], w[1], T(0));  // kept apart
}

}  // namespace
}  // namespace fw
