// tsk/wide.hpp — the integer steps of tsk::Fixed's products and quotients, in 32-bit words.
//
// 32-bit targets have no 64-bit divide instruction, and ARMv6-M (Cortex-M0/M0+) has neither a
// divider nor a 32 x 32 -> 64-bit multiply: libgcc's __aeabi_uidivmod is a loop of ~80
// instructions there and __aeabi_lmul twice the work of the 16-bit halves below. So on ARMv6-M a
// product is formed from 16-bit halves (two multiplies when a factor is in [0, 1]), and several
// quotients by one divisor share one reciprocal, after which each is multiplies and a correction
// or two. All results equal the exact rounded ones; tests/tsk/test_fixed_wide.cpp checks each
// path against 64-bit arithmetic.
#ifndef TSK_WIDE_HPP
#define TSK_WIDE_HPP

#include <cstdint>

// Paths kept out of line so that the inlined common case stays small (code size matters on
// the targets this is for): TSK_COLD for the rare ones, TSK_NOINLINE for the large ones.
#if defined(__GNUC__)
#define TSK_COLD __attribute__((cold, noinline))
#define TSK_NOINLINE __attribute__((noinline))
#else
#define TSK_COLD
#define TSK_NOINLINE
#endif

namespace tsk::detail {

struct Wide {
  std::uint32_t hi, lo;
};

/// a · b in two words, for a, b < 2^31, from 16 x 16-bit products (each partial < 2^31).
constexpr Wide product_by_halves(std::uint32_t a, std::uint32_t b) noexcept {
  const std::uint32_t ah = a >> 16, al = a & 0xFFFFu, bh = b >> 16, bl = b & 0xFFFFu;
  const std::uint32_t mid = ah * bl + al * bh;  // < 2^32
  std::uint32_t lo = al * bl;
  std::uint32_t hi = ah * bh + (mid >> 16);
  const std::uint32_t mid_low = mid << 16;
  lo += mid_low;
  hi += lo < mid_low ? 1u : 0u;
  return {hi, lo};
}

/// a · b / 2^16 rounded half up, at most `limit`; a, b < 2^31, both above 2^16.
// a · b = hh · 2^32 + mid · 2^16 + ll: the rounded shift by 16 is hh · 2^16 + mid +
// (ll + 2^15) / 2^16, exactly, and needs no carry between words. Four multiplies: one copy.
TSK_NOINLINE constexpr std::uint32_t q16_product_of_large(std::uint32_t a, std::uint32_t b,
                                                          std::uint32_t limit) noexcept {
  const std::uint32_t ah = a >> 16, al = a & 0xFFFFu, bh = b >> 16, bl = b & 0xFFFFu;
  const std::uint32_t hh = ah * bh;
  if (hh >= 0x8000u) return limit;
  // With hh < 2^15 and ah, bh >= 1: mid <= (2^16 - 1)(ah + bh) < 2^31, so r < 2^32.
  const std::uint32_t mid = ah * bl + al * bh;
  const std::uint32_t r = (hh << 16) + mid + ((al * bl + 0x8000u) >> 16);
  return r >= limit ? limit : r;
}

/// a · b / 2^F rounded half up, at most `limit`; a, b < 2^31; from 16-bit halves.
template <int F>
constexpr std::uint32_t scaled_product_by_halves(std::uint32_t a, std::uint32_t b,
                                                 std::uint32_t limit) noexcept {
  if constexpr (F == 16) {
    const std::uint32_t small = a < b ? a : b, large = a < b ? b : a;
    if (small > 0x10000u) return q16_product_of_large(a, b, limit);
    // A degree, a slope up to 1, an offset within an edge: two multiplies (<= 2^31 - 1).
    const std::uint32_t r = (large >> 16) * small + (((large & 0xFFFFu) * small + 0x8000u) >> 16);
    return r >= limit ? limit : r;
  } else {
    Wide p = product_by_halves(a, b);
    const std::uint32_t half = std::uint32_t(1) << (F - 1);
    p.lo += half;
    p.hi += p.lo < half ? 1u : 0u;
    if (p.hi >= (std::uint32_t(1) << (F - 1))) return limit;
    const std::uint32_t r = (p.hi << (32 - F)) | (p.lo >> F);
    return r >= limit ? limit : r;
  }
}

/// a · s / 2^16 rounded half away from zero, for a in [-2^30, 2^30) and 0 <= s <= 2^16 (a
/// degree, a slope or width up to 1.0): two multiplies on the signed value, no magnitudes. With
/// a = ah · 2^16 + al (ah = a >> 16, 0 <= al < 2^16), a · s = ah · s · 2^16 + al · s, and the
/// rounding of the signed product is floor((a · s + 2^15 - [a < 0]) / 2^16). |result| <= 2^30.
constexpr std::int32_t q16_product_by_small(std::int32_t a, std::uint32_t s) noexcept {
  const std::uint32_t al = static_cast<std::uint32_t>(a) & 0xFFFFu;
  const std::uint32_t low = (al * s + (a < 0 ? 0x7FFFu : 0x8000u)) >> 16;  // al · s < 2^32 - 2^16
  return (a >> 16) * static_cast<std::int32_t>(s) + static_cast<std::int32_t>(low);
}

/// a · b / 2^F rounded half up, at most `limit`; a, b < 2^31.
template <int F>
constexpr std::uint32_t scaled_product(std::uint32_t a, std::uint32_t b,
                                       std::uint32_t limit) noexcept {
#if defined(__ARM_ARCH_6M__)
  return scaled_product_by_halves<F>(a, b, limit);
#else
  const std::uint64_t r = (static_cast<std::uint64_t>(a) * b + (std::uint64_t(1) << (F - 1))) >> F;
  return r >= limit ? limit : static_cast<std::uint32_t>(r);
#endif
}

/// The high word of a · b, for a, b < 2^31.
constexpr std::uint32_t high_word(std::uint32_t a, std::uint32_t b) noexcept {
#if defined(__ARM_ARCH_6M__)
  return product_by_halves(a, b).hi;
#else
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(a) * b) >> 32);
#endif
}

/// What quotient_with() needs to divide by d (d > 0): floor((2^32 - 1) / d) for
/// 2 <= d <= 2^(33-F) (up to 2.0: a partition's firing total is 1 give or take rounding), else
/// 0 (no reciprocal: divide). d = 2^F (1.0 exactly, wherever one term is at full height) needs
/// no division.
template <int F>
constexpr std::uint32_t reciprocal(std::uint32_t d) noexcept {
  static_assert(F >= 2, "2^(33-F) must fit 32 bits");
  if (d < 2 || d > (std::uint32_t(1) << (33 - F))) return 0;
  if (d == (std::uint32_t(1) << F)) return 0xFFFFFFFFu >> F;
  if constexpr (F == 16) {
    // A partition's total is 1.0 up to the rounding of its degrees. Within 1.0 ± 2^-8,
    // 2^17 - d (the tangent of 2^32/d at 2^16, never above it) falls short by
    // (2^16 - d)^2 / d < 2: a correction or two instead of a ~300-instruction library division.
    if (d - 0xFF00u <= 0x200u) {
      std::uint32_t r = 0x20000u - d;
      std::uint32_t rest = 0xFFFFFFFFu - r * d;  // r · d < 2^32 (d != 2^16), so rest >= 0
      while (rest >= d) {
        ++r;
        rest -= d;
      }
      return r;
    }
  }
  return 0xFFFFFFFFu / d;
}

/// n · 2^F / d rounded half up, at most `limit`, for n < 2^31 and recip = reciprocal<F>(d) != 0:
/// the integer and the fraction part are each estimated with the reciprocal, a little short
/// (below), and corrected.
template <int F>
constexpr std::uint32_t quotient_with(std::uint32_t n, std::uint32_t d, std::uint32_t recip,
                                      std::uint32_t limit) noexcept {
  // recip >= 2^32/d - 1, so n · recip / 2^32 falls short of n / d by at most n / 2^32 < 1/2.
  std::uint32_t q = high_word(n, recip);
  std::uint32_t r = n - q * d;  // < 2d
  if (r >= d) {
    ++q;
    r -= d;
  }
  if (q >= (std::uint32_t(1) << (31 - F))) return limit;
  // r < d: r · recip < 2^32, and r · recip / 2^(32-F) falls short of r · 2^F / d by at most
  // r / 2^(32-F) < d / 2^(32-F) <= 2. The remainder r · 2^F - f · d is below 3d < 2^32, so
  // computing it modulo 2^32 (r · 2^F itself may not fit) is exact.
  std::uint32_t f = (r * recip) >> (32 - F);
  r = (r << F) - f * d;
  while (r >= d) {
    ++f;
    r -= d;
  }
  q = (q << F) | f;
  if ((r << 1) >= d) ++q;
  return q >= limit ? limit : q;
}

}  // namespace tsk::detail

#endif  // TSK_WIDE_HPP
