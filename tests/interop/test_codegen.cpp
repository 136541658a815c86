// Generated headers (bicopter fis codegen, run at build time) compiled into this test:
// the header, the FLL reader and the FIS reader give bit-identical outputs for one model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fll.hpp"
#include "features_model.hpp"
#include "rig_fis.hpp"
#include "rig_fll.hpp"
#include "rig_float.hpp"
#include "rig_q16.hpp"
#include "support.hpp"

using namespace bicopter::interop;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <typename E>
std::unique_ptr<E> generated(tsk::Status (*build)(E&)) {
  auto e = std::make_unique<E>();
  EXPECT_EQ(build(*e), tsk::Status::Ok);
  return e;
}

}  // namespace

TEST(Codegen, HeaderHasExactCapacitiesAndNames) {
  EXPECT_EQ(rig_fll::Engine::max_inputs, 2u);
  EXPECT_EQ(rig_fll::Engine::max_outputs, 2u);
  EXPECT_EQ(rig_fll::Engine::max_terms, 8u);
  EXPECT_EQ(rig_fll::Engine::max_rules, 6u);
  EXPECT_STREQ(rig_fll::kInputNames[1], "rate");
  EXPECT_STREQ(rig_fll::kOutputNames[0], "u");
  static_assert(std::is_same_v<rig_float::value_type, float>);
}

TEST(Codegen, HeaderFllReaderAndFisReaderAreBitIdentical) {
  const auto from_fll_header = generated<rig_fll::Engine>(&rig_fll::build);
  const auto from_fis_header = generated<rig_fis::Engine>(&rig_fis::build);
  auto fll =
      read_fll(interop_test::slurp(std::string(BICOPTER_INTEROP_DATA) + "/rig.fll"), "rig.fll");
  auto fis =
      read_fis(interop_test::slurp(std::string(BICOPTER_INTEROP_DATA) + "/rig.fis"), "rig.fis");
  ASSERT_TRUE(fll && fis);
  auto ev_fll = Evaluator::create(*fll.value);
  auto ev_fis = Evaluator::create(*fis.value);
  ASSERT_TRUE(ev_fll && ev_fis);
  std::size_t compared = 0, no_rule = 0;
  for (double e = -41; e <= 41; e += 0.173) {
    for (double r = -215; r <= 215; r += 1.37) {
      const double x[2] = {e, r};
      double a[2] = {0, 0}, b[2] = {0, 0};
      const tsk::Status sa = from_fll_header->evaluate(x, a);
      const tsk::Status sb = from_fis_header->evaluate(x, b);
      ASSERT_EQ(sa, sb);
      const auto ya = ev_fll.value->evaluate({e, r});
      const auto yb = ev_fis.value->evaluate({e, r});
      for (std::size_t o = 0; o < 2; ++o) {
        ASSERT_TRUE(same_bits(a[o], b[o])) << e << " " << r;
        ASSERT_TRUE(same_bits(ya[o], yb[o]) || (std::isnan(ya[o]) && std::isnan(yb[o])));
        if (std::isnan(ya[o])) {
          // No rule fired for this output: the header reports it and falls back to 0.
          ASSERT_EQ(sa, tsk::Status::NoRuleFired);
          ASSERT_EQ(a[o], 0.0);
          ++no_rule;
        } else {
          ASSERT_TRUE(same_bits(a[o], ya[o])) << e << " " << r << " " << a[o] << " " << ya[o];
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 50000u);
  EXPECT_GT(no_rule, 0u);
}

TEST(Codegen, FeatureHeaderEqualsTheEngineTheEvaluatorBuilds) {
  const auto header = generated<features_model::Engine>(&features_model::build);
  auto m =
      read_fll(interop_test::slurp(std::string(BICOPTER_INTEROP_DATA) + "/features.fll"), "f.fll");
  ASSERT_TRUE(m);
  auto spec = make_spec(*m.value);
  ASSERT_TRUE(spec);
  using Big = tsk::Engine<double, kMaxInputs, 8, kMaxTerms, kMaxRules>;
  auto big = std::make_unique<Big>();
  ASSERT_EQ(build_engine(*spec.value, *big), tsk::Status::Ok);
  for (double a = -1.3; a <= 1.3; a += 0.0131) {
    for (double b = -1; b <= 11; b += 0.097) {
      const double x[2] = {a, b};
      double y1[3] = {0, 0, 0}, y2[3] = {0, 0, 0};
      ASSERT_EQ(header->evaluate(x, y1), big->evaluate(x, y2));
      for (std::size_t o = 0; o < 3; ++o) ASSERT_TRUE(same_bits(y1[o], y2[o]));
    }
  }
}

TEST(Codegen, FloatHeaderIsCloseToDouble) {
  const auto f = generated<rig_float::Engine>(&rig_float::build);
  const auto d = generated<rig_fll::Engine>(&rig_fll::build);
  for (double e = -30; e <= 30; e += 0.7) {
    const float xf[2] = {static_cast<float>(e), 12.5f};
    const double xd[2] = {static_cast<double>(xf[0]), 12.5};
    float yf[2] = {0, 0};
    double yd[2] = {0, 0};
    f->evaluate(xf, yf);
    d->evaluate(xd, yd);
    EXPECT_NEAR(static_cast<double>(yf[0]), yd[0], 1e-4) << e;
  }
}

// --type q16_16: raw-integer constants and a constexpr engine, identical to the same model
// converted to Q16.16 at run time. (How close Q16.16 comes to double depends on the firing
// totals, docs/tsk.md "Fixed point"; tests/tsk/test_fixed.cpp checks the bounds.)
TEST(Codegen, FixedPointHeaderBuildsAtCompileTimeAndEqualsTheRuntimeConversion) {
  static_assert(std::is_same_v<rig_q16::value_type, tsk::q16_16>);
  static constexpr rig_q16::Engine fixed = rig_q16::make();
  static_assert(fixed.valid(), "the generated q16_16 model validates at compile time");
  auto m =
      read_fll(interop_test::slurp(std::string(BICOPTER_INTEROP_DATA) + "/rig.fll"), "rig.fll");
  ASSERT_TRUE(m);
  auto spec = make_spec(*m.value);
  ASSERT_TRUE(spec);
  auto converted = std::make_unique<rig_q16::Engine>();
  ASSERT_EQ(build_engine(*spec.value, *converted), tsk::Status::Ok);
  std::size_t compared = 0, fired = 0;
  for (double e = -41; e <= 41; e += 0.173) {
    for (double r = -215; r <= 215; r += 1.37) {
      const tsk::q16_16 xf[2] = {tsk::q16_16(e), tsk::q16_16(r)};
      tsk::q16_16 a[2], b[2];
      const tsk::Status s = fixed.evaluate(xf, a);
      ASSERT_EQ(s, converted->evaluate(xf, b));
      for (std::size_t o = 0; o < 2; ++o) ASSERT_EQ(a[o], b[o]) << e << " " << r;
      ++compared;
      if (s == tsk::Status::Ok) ++fired;
    }
  }
  EXPECT_GT(compared, 100000u);
  EXPECT_GT(fired, compared / 2);
}
