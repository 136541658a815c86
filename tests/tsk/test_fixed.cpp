// tsk::q16_16: saturating arithmetic, the stated error bounds of every membership shape and of
// the weighted average against double, and the engines' status and fallback contract.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "fixed_error_bound.hpp"
#include "paper_shaped.hpp"
#include "tsk.hpp"

namespace {

using X = tsk::q16_16;
constexpr double kLsb = 1.0 / 65536.0;
constexpr std::int32_t kInf = X::kInfRaw;

X raw(std::int32_t r) { return X::from_raw(r); }

// ---- arithmetic -----------------------------------------------------------------------------

enum class Op { Add, Sub, Mul, Div };

struct ArithmeticCase {
  const char* what;
  Op op;
  std::int32_t a, b, expected;  // raw values
};

X apply(Op op, X a, X b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
  }
  return X{};
}

TEST(Fixed, ArithmeticTable) {
  const ArithmeticCase cases[] = {
      {"1.5 + 2.25", Op::Add, 98304, 147456, 245760},
      {"-1 - 0.5", Op::Sub, -65536, 32768, -98304},
      {"1.5 * -2", Op::Mul, 98304, -131072, -196608},
      {"1 LSB * 0.5 rounds half away from zero", Op::Mul, 1, 32768, 1},
      {"-1 LSB * 0.5 rounds half away from zero", Op::Mul, -1, 32768, -1},
      {"1 LSB * 0.25 rounds to 0", Op::Mul, 1, 16384, 0},
      {"1 / 3 rounds to nearest", Op::Div, 65536, 196608, 21845},
      {"2 / 3 rounds to nearest", Op::Div, 131072, 196608, 43691},
      {"-2 / 3 rounds half away", Op::Div, -131072, 196608, -43691},
      {"7 / -2 (divisor above 1.0: long division)", Op::Div, 458752, -131072, -229376},
      {"1 / 1000 (large divisor)", Op::Div, 65536, 65536000, 66},
      {"overflow of + saturates to +inf", Op::Add, kInf - 5, 10, kInf},
      {"overflow of - saturates to -inf", Op::Sub, -kInf + 5, 10, -kInf},
      {"overflow of * saturates with sign", Op::Mul, 200 << 16, -(200 << 16), -kInf},
      {"quotient beyond range saturates", Op::Div, 30000 << 16, 1, kInf},
      {"x / 0 is inf with x's sign", Op::Div, -65536, 0, -kInf},
      {"0 / 0 is 0", Op::Div, 0, 0, 0},
      {"inf absorbs +", Op::Add, kInf, -(1000 << 16), kInf},
      {"-inf absorbs -", Op::Sub, -kInf, -(1000 << 16), -kInf},
      {"inf * negative is -inf", Op::Mul, kInf, -1, -kInf},
      {"0 * inf is 0", Op::Mul, 0, kInf, 0},
      {"finite / inf is 0", Op::Div, 65536, kInf, 0},
      {"inf / finite is inf", Op::Div, -kInf, 65536, -kInf},
  };
  for (const ArithmeticCase& c : cases) {
    EXPECT_EQ(apply(c.op, raw(c.a), raw(c.b)).raw(), c.expected) << c.what;
  }
}

TEST(Fixed, ConversionsRoundSaturateAndHaveNoNaN) {
  EXPECT_EQ(X(1.5).raw(), 98304);
  EXPECT_EQ(X(-0.00001).raw(), -1);  // -0.655 LSB rounds to -1
  EXPECT_EQ(X(1e9).raw(), kInf);
  EXPECT_EQ(X(-1e9).raw(), -kInf);
  EXPECT_EQ(X(std::numeric_limits<double>::quiet_NaN()).raw(), kInf);
  EXPECT_EQ(X(-40000).raw(), -kInf);                                      // int beyond the range
  EXPECT_EQ(raw(std::numeric_limits<std::int32_t>::min()).raw(), -kInf);  // negation stays exact
  EXPECT_TRUE(std::isinf(raw(kInf).to_double()));
  EXPECT_EQ(static_cast<float>(X(-2.75)), -2.75f);
  EXPECT_FALSE(tsk::detail::finite(raw(-kInf)));
  EXPECT_TRUE(tsk::detail::finite(raw(kInf - 1)));
}

// Every non-saturating result is within half an LSB of the exact value of the same operands.
TEST(Fixed, OperationsRoundToNearest) {
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::int32_t>(state >> 40) - (1 << 23);  // ±128 in Q16.16
  };
  for (int i = 0; i < 20000; ++i) {
    const X a = raw(next()), b = raw(next() / ((i % 7) + 1));
    const double da = a.to_double(), db = b.to_double();
    EXPECT_LE(std::fabs((a + b).to_double() - (da + db)), 0.0);
    EXPECT_LE(std::fabs((a * b).to_double() - da * db), 0.5 * kLsb) << da << " * " << db;
    if (b.raw() != 0 && std::fabs(da / db) < 32767.0) {
      EXPECT_LE(std::fabs((a / b).to_double() - da / db), 0.5 * kLsb) << da << " / " << db;
    }
  }
}

TEST(Fixed, ExpAndLog2) {
  double exp_rel = 0.0, log2_abs = 0.0;
  for (int k = -11 * 4096; k <= 10 * 4096; ++k) {
    const X x = raw(k * 16);
    const double exact = std::exp(x.to_double());
    const double got = tsk::ScalarTraits<X>::exp(x).to_double();
    exp_rel = std::fmax(exp_rel, std::fabs(got - exact) / std::fmax(exact, 1.0));
  }
  for (int k = 1; k < (1 << 30); k += 9973) {
    const X x = raw(k);
    log2_abs =
        std::fmax(log2_abs, std::fabs(tsk::detail::log2(x).to_double() - std::log2(x.to_double())));
  }
  EXPECT_LE(exp_rel, 2.5 * kLsb);   // 1 LSB of 2^f, up to 1.5 LSB from the rounded exponent
  EXPECT_LE(log2_abs, 1.1 * kLsb);  // truncated fraction bits, squarings rounded in Q30
  EXPECT_EQ(tsk::ScalarTraits<X>::exp(X(11)).raw(), kInf);
  EXPECT_EQ(tsk::ScalarTraits<X>::exp(X(-12)).raw(), 0);
  EXPECT_EQ(tsk::ScalarTraits<X>::pow(X(0), X(2)).raw(), 0);
  EXPECT_EQ(tsk::ScalarTraits<X>::pow(X(3), X(0)).raw(), 65536);
}

// ---- memberships: the stated bounds (docs/tsk.md), breakpoints exact in Q16.16 -------------

struct ShapeCase {
  const char* what;
  tsk::Term<double> term;
  double bound_lsb;
};

tsk::Term<X> to_fixed(const tsk::Term<double>& t) {
  auto c = [](double v) { return X(v); };
  return {t.shape, c(t.a), c(t.b), c(t.c), c(t.d), c(t.height)};
}

TEST(Fixed, MembershipErrorWithinStatedBoundOfEachShape) {
  const ShapeCase cases[] = {
      {"triangle", tsk::triangle(-3.25, 0.5, 7.0), 1.0},
      {"trapezoid, height 0.75", tsk::trapezoid(-3.25, -1.0, 0.5, 7.0, 0.75), 1.0},
      {"left shoulder", tsk::left_shoulder(-1.0, 2.5), 1.0},
      {"right shoulder", tsk::right_shoulder(-1.0, 2.5), 1.0},
      {"ramp, falling", tsk::ramp(4.0, -2.5), 1.0},
      {"rectangle", tsk::rectangle(-1.0, 2.5), 0.0},
      {"s-shape", tsk::s_shape(-3.25, 7.0), 2.0},
      {"z-shape", tsk::z_shape(-3.25, 7.0), 2.0},
      {"pi-shape", tsk::pi_shape(-8.0, -2.0, 1.0, 6.5), 3.0},
      {"gaussian", tsk::gaussian(0.5, 2.25), 4.0},
      {"gaussian, narrow", tsk::gaussian(0.5, 0.25), 4.0},
      {"sigmoid", tsk::sigmoid(0.5, 1.5), 3.0},
      {"sigmoid, steep falling", tsk::sigmoid(0.5, -8.0), 3.0},
      {"bell, slope 1", tsk::bell(0.5, 4.0, 1.0), 2.5 + 0.5},
      {"bell, slope 2.5", tsk::bell(0.5, 2.0, 2.5), 2.5 + 1.25},
      {"bell, slope 5", tsk::bell(-1.5, 3.0, 5.0), 2.5 + 2.5},
  };
  for (const ShapeCase& c : cases) {
    const tsk::Term<X> fixed = to_fixed(c.term);
    ASSERT_EQ(tsk::validate_term(fixed), tsk::Status::Ok) << c.what;
    double worst = 0.0;
    for (int k = -20 * 4096; k <= 20 * 4096; ++k) {
      const X x = raw(k * 16 + 3);  // ±20, off the breakpoints' grid
      const double err =
          std::fabs(tsk::membership(fixed, x).to_double() - tsk::membership(c.term, x.to_double()));
      worst = std::fmax(worst, err);
    }
    EXPECT_LE(worst, c.bound_lsb * kLsb) << c.what << ": " << worst / kLsb << " LSB";
  }
}

// ---- the weighted average: the paper-shaped controller over its whole input range -----------

TEST(Fixed, PaperShapedWithinDerivedBoundEverywhere) {
  constexpr paper_shaped::Fast<X> fast = paper_shaped::make_fast<X>();
  static_assert(fast.valid(), "a q16_16 engine builds and validates at compile time");
  paper_shaped::General<X> general;
  ASSERT_EQ(paper_shaped::build(general), tsk::Status::Ok);
  paper_shaped::Fast<double> exact;
  ASSERT_EQ(paper_shaped::build(exact), tsk::Status::Ok);

  double worst = 0.0, worst_bound = 0.0;
  for (std::int32_t r = -31 * 65536; r <= 31 * 65536; r += 61) {
    const X x = raw(r);
    X uf[2], ug[2];
    double ud[2];
    ASSERT_EQ(fast.evaluate(x, uf), tsk::Status::Ok);
    ASSERT_EQ(general.evaluate(&x, ug), tsk::Status::Ok);
    ASSERT_EQ(exact.evaluate(x.to_double(), ud), tsk::Status::Ok);
    for (tsk::Index o = 0; o < 2; ++o) {
      const double bound = fixed_error_bound::partition(exact, x.to_double(), o);
      const double ef = std::fabs(uf[o].to_double() - ud[o]);
      const double eg = std::fabs(ug[o].to_double() - ud[o]);
      ASSERT_LE(ef, bound) << "fast, e = " << x.to_double() << ", u" << o + 1;
      ASSERT_LE(eg, bound) << "general, e = " << x.to_double() << ", u" << o + 1;
      worst = std::fmax(worst, std::fmax(ef, eg));
      worst_bound = std::fmax(worst_bound, bound);
    }
  }
  EXPECT_LE(worst_bound, 0.01);  // duty-%
  EXPECT_GT(worst, 0.0);         // the comparison sees the rounding at all
}

// ---- the status and fallback contract --------------------------------------------------------

TEST(Fixed, StatusesAndFallbacks) {
  tsk::PartitionEngine<X, 2, 1> e;
  e.set_input({X(-10), X(10), false});
  tsk::OutputOptions<X> out;
  out.fallback = X(42);
  e.add_output(out);
  e.add_term(tsk::triangle(X(-1), X(0), X(1)));
  e.add_term(tsk::triangle(X(0), X(1), X(2)));
  e.set_linear(0, 0, X(1), X(0));
  e.set_linear(1, 0, X(30000), X(0));  // 30000 * e overflows for e > ~1.09
  ASSERT_EQ(e.validate(), tsk::Status::Ok);

  X y{};
  EXPECT_EQ(e.evaluate(X(0.5), &y), tsk::Status::Ok);
  EXPECT_EQ(e.evaluate(X(5), &y), tsk::Status::NoRuleFired);
  EXPECT_EQ(y, X(42));
  EXPECT_EQ(e.evaluate(X(std::numeric_limits<double>::quiet_NaN()), &y),
            tsk::Status::NonFiniteInput);
  EXPECT_EQ(y, X(42));
  EXPECT_EQ(e.evaluate(X(1.5), &y), tsk::Status::NonFiniteOutput);  // saturated, not wrapped
  EXPECT_EQ(y, X(42));
}

}  // namespace
