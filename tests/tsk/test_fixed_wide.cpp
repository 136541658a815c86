// The integer steps of tsk::q16_16 (tsk/wide.hpp) against 64-bit arithmetic: the 16-bit-halves
// products the Cortex-M0 build uses, and quotients through a shared reciprocal, which must
// equal the rounded quotient exactly.
#include <gtest/gtest.h>

#include <cstdint>

#include "tsk.hpp"

namespace {

constexpr std::uint32_t kLimit = 0x7FFFFFFFu;

std::uint32_t product_reference(std::uint32_t a, std::uint32_t b) {
  const std::uint64_t r = (static_cast<std::uint64_t>(a) * b + 0x8000u) >> 16;
  return r >= kLimit ? kLimit : static_cast<std::uint32_t>(r);
}

std::uint32_t quotient_reference(std::uint32_t n, std::uint32_t d) {
  const std::uint64_t q = ((static_cast<std::uint64_t>(n) << 16) + d / 2) / d;  // half up
  return q >= kLimit ? kLimit : static_cast<std::uint32_t>(q);
}

// Magnitudes below 2^31, spread over every size (the shift) with random low bits.
struct Magnitudes {
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;
  std::uint32_t next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const auto bits = static_cast<std::uint32_t>(state >> 32);
    return (bits & 0x7FFFFFFFu) >> (state >> 27 & 31);
  }
};

// An edge case: two unsigned operands (factors, or numerator and divisor).
struct Operands {
  const char* what;
  std::uint32_t a, b;
};

TEST(FixedWide, ProductByHalvesEqualsTheWideProduct) {
  const Operands edges[] = {
      {"zero", 0, 123456789},
      {"one times one", 65536, 65536},
      {"small factor exactly 2^16", 65536, 0x7FFFFFFEu},
      {"small factor just above 2^16", 65537, 0x7FFFFFFEu},
      {"half LSB rounds up", 1, 32768},
      {"just below half rounds down", 1, 32767},
      {"largest in range", 0xB504F333u >> 1, 0xB504F333u >> 1},
      {"saturating", 0x7FFFFFFEu, 0x7FFFFFFEu},
      {"high words alone overflow", 0x00800000u, 0x01000000u},
      {"largest middle words", 0x7FFFFFFFu - 1, 0x0001FFFFu},
  };
  for (const Operands& c : edges) {
    EXPECT_EQ(tsk::detail::scaled_product_by_halves<16>(c.a, c.b, kLimit),
              product_reference(c.a, c.b))
        << c.what;
    EXPECT_EQ(tsk::detail::scaled_product_by_halves<16>(c.b, c.a, kLimit),
              product_reference(c.a, c.b))
        << c.what << " (swapped)";
  }
  Magnitudes m;
  for (int i = 0; i < 200000; ++i) {
    const std::uint32_t a = m.next(), b = m.next();
    ASSERT_EQ(tsk::detail::scaled_product_by_halves<16>(a, b, kLimit), product_reference(a, b))
        << a << " * " << b;
  }
}

// The signed two-multiply product equals the magnitudes' product with the sign applied (what
// operator* computes), ties away from zero included.
TEST(FixedWide, SignedProductBySmallFactorRoundsHalfAwayFromZero) {
  const auto reference = [](std::int32_t a, std::uint32_t s) {
    const std::uint32_t m = product_reference(
        a < 0 ? 0u - static_cast<std::uint32_t>(a) : static_cast<std::uint32_t>(a), s);
    return a < 0 ? -static_cast<std::int32_t>(m) : static_cast<std::int32_t>(m);
  };
  struct Case {
    const char* what;
    std::int32_t a;
    std::uint32_t s;
  };
  const Case edges[] = {
      {"-1 LSB * 0.5 rounds to -1", -1, 32768},
      {"1 LSB * 0.5 rounds to 1", 1, 32768},
      {"-1 LSB * 0.25 rounds to 0", -1, 16384},
      {"-3 LSB * 0.5 rounds to -2", -3, 32768},
      {"times 0", -123456, 0},
      {"times 1.0", -123456, 65536},
      {"lowest a, times 1.0", -0x40000000, 65536},
      {"highest a, times 1.0", 0x3FFFFFFF, 65536},
      {"lowest a, just below 1.0", -0x40000000, 65535},
      {"-0.5 LSB tie below -2^16", -65537, 32768},
  };
  for (const Case& c : edges) {
    EXPECT_EQ(tsk::detail::q16_product_by_small(c.a, c.s), reference(c.a, c.s)) << c.what;
  }
  Magnitudes m;
  for (int i = 0; i < 200000; ++i) {
    const auto a = static_cast<std::int32_t>(m.next() >> 1) * ((i & 1) ? -1 : 1);  // ±2^30
    const std::uint32_t s = m.next() % 65537;
    ASSERT_EQ(tsk::detail::q16_product_by_small(a, s), reference(a, s)) << a << " * " << s;
  }
}

TEST(FixedWide, QuotientThroughTheReciprocalIsExact) {
  const Operands edges[] = {
      {"divisor 1.0 (no division for the reciprocal)", 12345678, 65536},
      {"divisor just below 1.0", 0x7FFFFFFEu, 65535},
      {"divisor just above 1.0 (the fraction two short)", 0x7FFFFFFEu, 65537},
      {"largest divisor with a reciprocal, 2.0", 0x7FFFFFFEu, 131072},
      {"tie at divisor 2.0 rounds up", 1, 131072},
      {"smallest divisor with a reciprocal", 32767, 2},
      {"quotient at the top of the range", 0x7FFF7FFFu, 65535},
      {"quotient beyond the range saturates", 0x40000000u, 3},
      {"ties round up", 1, 2},
      {"one third", 65536, 196608 / 3},
  };
  for (const Operands& c : edges) {
    const std::uint32_t recip = tsk::detail::reciprocal<16>(c.b);
    ASSERT_NE(recip, 0u) << c.what;
    EXPECT_EQ(tsk::detail::quotient_with<16>(c.a, c.b, recip, kLimit), quotient_reference(c.a, c.b))
        << c.what;
  }
  // The reciprocal itself, near 1.0 from the tangent (every divisor there) and elsewhere by
  // division.
  for (std::uint32_t d = 2; d <= 131072; d += (d > 0xFE00u && d < 0x10200u) ? 1 : 97) {
    ASSERT_EQ(tsk::detail::reciprocal<16>(d), 0xFFFFFFFFu / d) << d;
  }
  EXPECT_EQ(tsk::detail::reciprocal<16>(1), 0u) << "divisor 1 LSB: divide";
  EXPECT_EQ(tsk::detail::reciprocal<16>(131073), 0u) << "divisor above 2.0: divide";
  Magnitudes m;
  for (int i = 0; i < 200000; ++i) {
    const std::uint32_t n = m.next();
    const std::uint32_t d = 2 + m.next() % 131071;  // 2 .. 2^17
    const std::uint32_t recip = tsk::detail::reciprocal<16>(d);
    ASSERT_NE(recip, 0u);
    ASSERT_EQ(tsk::detail::quotient_with<16>(n, d, recip, kLimit), quotient_reference(n, d))
        << n << " / " << d;
  }
}

// The signed wrapper: the engines' quotient(n, d, reciprocal(d)) equals n / d, signs,
// infinities and the divisors without a reciprocal included.
TEST(FixedWide, SharedReciprocalQuotientEqualsDivision) {
  using X = tsk::q16_16;
  using Traits = tsk::ScalarTraits<X>;
  const std::int32_t values[] = {0,           1,          -1,          65535,    65536,
                                 -65536,      65537,      98304,       -1234567, 0x7FFFFFFE,
                                 -0x7FFFFFFE, X::kInfRaw, -X::kInfRaw, 131072,   3};
  for (const std::int32_t n : values) {
    for (const std::int32_t d : values) {
      const X xn = X::from_raw(n), xd = X::from_raw(d);
      EXPECT_EQ(Traits::quotient(xn, xd, Traits::reciprocal(xd)).raw(), (xn / xd).raw())
          << n << " / " << d;
    }
  }
}

}  // namespace
