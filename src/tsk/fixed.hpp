// tsk/fixed.hpp — a saturating fixed-point scalar for targets without an FPU.
//
// Fixed<F> is a signed 32-bit integer counting units of 2^-F; tsk::q16_16 = Fixed<16> covers
// ±32767.99998 with a resolution (one LSB) of 2^-16 ≈ 1.53e-5. The engines take it as T like
// float or double (ScalarTraits below), with integer arithmetic only: no floating-point
// instruction or soft-float helper is generated unless the caller converts from or to
// float/double at run time (converting constants is constexpr, done by the compiler).
//
// Why Q16.16 for a controller like the paper's. Angle errors stay within ±60 deg and duty
// within 0..100 %; a rule's consequent a·e + b and the products μ·z of the weighted average
// reach a few hundred, which needs about 10 integer bits (with sign), and Q16.16 leaves a
// factor ~100 of headroom. Firing degrees in [0, 1] then carry 16 fractional bits; their error
// enters an output as ε_μ·|z_i − y|/Σμ: at most 4.9e-4 duty-% on the paper-shaped controller
// (docs/tsk.md, "Fixed point", derives the bounds the tests check). Fewer integer
// bits (Q8.24) would overflow a·e + b; more (Q24.8) would cost firing degrees their precision.
//
// Arithmetic: + − * / round to nearest, ties away from zero (products are formed in 64 bits,
// quotients by 32-bit long division) and saturate. The two extreme values ±(2^31 − 1) LSB stand for
// ±infinity: results that overflow become them, they absorb further arithmetic (inf + x = inf, inf
// · x = ±inf for x ≠ 0, x / 0 = ±inf, 0 · inf = 0 / 0 = 0), and finite() is false for them, so an
// engine whose consequent overflows reports NonFiniteOutput and falls back, as it does with float.
// There is no NaN: converting a NaN gives +infinity, which the engines take as a non-finite input.
//
// exp, pow (via exp2 and log2) are integer-only too, for the Gaussian, Bell and Sigmoid terms;
// their errors are stated in docs/tsk.md.
#ifndef TSK_FIXED_HPP
#define TSK_FIXED_HPP

#include <cstdint>
#include <limits>
#include <type_traits>

#include "tsk/scalar.hpp"
#include "tsk/wide.hpp"

namespace tsk {

template <int F>
class Fixed {
  static_assert(F > 0 && F < 30, "fractional bits must leave room for sign and integer part");

 public:
  using raw_type = std::int32_t;
  static constexpr int frac_bits = F;
  static constexpr raw_type kInfRaw = std::numeric_limits<raw_type>::max();  ///< +infinity
  static constexpr raw_type kOneRaw = raw_type(1) << F;

  constexpr Fixed() noexcept = default;
  // Implicit from integers, so that T(0), T(1) and `T weight = 1` work as for float; only from
  // integers, so that `q16_16 x = 0.5` does not compile (it would truncate through int).
  template <typename I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  constexpr Fixed(I v) noexcept  // NOLINT(google-explicit-constructor)
      : raw_(from_integer(v)) {}
  /// Rounds to nearest; NaN becomes +infinity. Meant for constants (constexpr): at run time on
  /// a target without an FPU it costs soft-float code.
  constexpr explicit Fixed(double v) noexcept : raw_(from_double(v)) {}
  /// In float arithmetic only (no double helpers on a single-precision or soft-float target).
  constexpr explicit Fixed(float v) noexcept : raw_(from_float(v)) {}

  /// The value raw · 2^-F (the most negative raw is taken as −infinity, so negation is exact).
  static constexpr Fixed from_raw(raw_type raw) noexcept {
    Fixed x;
    x.raw_ = raw < -kInfRaw ? -kInfRaw : raw;
    return x;
  }
  constexpr raw_type raw() const noexcept { return raw_; }
  constexpr bool infinite() const noexcept {
    // Modulo 2^32, -infinity is +infinity + 2 (and INT32_MIN, between them, never occurs):
    // one subtraction and one unsigned comparison.
    return static_cast<std::uint32_t>(raw_) - static_cast<std::uint32_t>(kInfRaw) <= 2u;
  }

  constexpr double to_double() const noexcept {
    if (raw_ == kInfRaw) return std::numeric_limits<double>::infinity();
    if (raw_ == -kInfRaw) return -std::numeric_limits<double>::infinity();
    return static_cast<double>(raw_) / static_cast<double>(kOneRaw);
  }
  constexpr explicit operator double() const noexcept { return to_double(); }
  constexpr explicit operator float() const noexcept {
    if (infinite())
      return raw_ > 0 ? std::numeric_limits<float>::infinity()
                      : -std::numeric_limits<float>::infinity();
    // The float conversion of the integer, then an exact power-of-two scaling.
    return static_cast<float>(raw_) * (1.0f / static_cast<float>(kOneRaw));
  }

  // ---- arithmetic ------------------------------------------------------------------------

  // raw_ is never INT32_MIN (from_raw and the operations keep it out), so negation is exact.
  friend constexpr Fixed operator-(Fixed a) noexcept { return make(-a.raw_); }
  friend constexpr Fixed operator+(Fixed a) noexcept { return a; }

  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    // The common case first, with one test: a in [-2^30 + 1, 2^30], b in [-2^30, 2^30) are
    // finite and their sum is within [-(2^31 - 1), 2^31 - 1] (the top being +infinity, as an
    // overflow to it should be). On 32-bit cores without a usable overflow flag in C++ this is
    // a third of the general path's instructions.
    const std::uint32_t ua = static_cast<std::uint32_t>(a.raw_);
    const std::uint32_t ub = static_cast<std::uint32_t>(b.raw_);
    if (((ua + 0x3FFFFFFFu) | (ub + 0x40000000u)) < 0x80000000u) {
      return make(static_cast<raw_type>(ua + ub));
    }
    return sum_of_any(a, b);
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept { return a + (-b); }

  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
#if defined(__ARM_ARCH_6M__)
    if constexpr (F == 16) {
      // Without a 32 x 32 -> 64-bit multiply, the products with a degree (or a factor up to
      // 1.0) in two multiplies on the signed value; both within ±2^30 are finite.
      const std::uint32_t ua = static_cast<std::uint32_t>(a.raw_);
      const std::uint32_t ub = static_cast<std::uint32_t>(b.raw_);
      if (((ua + 0x40000000u) | (ub + 0x40000000u)) < 0x80000000u) {
        if (ub <= 0x10000u) return make(detail::q16_product_by_small(a.raw_, ub));
        if (ua <= 0x10000u) return make(detail::q16_product_by_small(b.raw_, ua));
      }
    }
#endif
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    const std::uint32_t ma = magnitude(a.raw_), mb = magnitude(b.raw_);
    // Both below 2^30: finite, and zero needs no test (0 · x = 0).
    if ((ma | mb) >= 0x40000000u) {
      if (ma == 0 || mb == 0) return Fixed{};
      if (a.infinite() || b.infinite()) return signed_infinity(negative);
    }
    // Rounded half up in magnitude, so the signed product rounds half away from zero.
    const std::uint32_t m = detail::scaled_product<F>(ma, mb, static_cast<std::uint32_t>(kInfRaw));
    const raw_type r = static_cast<raw_type>(m);  // m <= kInfRaw
    return make(negative ? -r : r);
  }

 private:
  // The general sum: infinities absorb, overflow saturates. Out of line, as it is rare.
  TSK_COLD static constexpr Fixed sum_of_any(Fixed a, Fixed b) noexcept {
    if (a.infinite()) return a;
    if (b.infinite()) return b;
    raw_type s = 0;
#if defined(__GNUC__)
    // 32-bit add and overflow flag: cheaper than a 64-bit sum on 32-bit targets.
    if (__builtin_add_overflow(a.raw_, b.raw_, &s)) return signed_infinity(a.raw_ < 0);
    return from_raw(s);
#else
    s = saturate(static_cast<std::int64_t>(a.raw_) + b.raw_);
    return make(s);
#endif
  }

 public:
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept { return quotient_of(a, b); }

 private:
  // Long division is large and slow either way: one copy, called.
  TSK_NOINLINE static constexpr Fixed quotient_of(Fixed a, Fixed b) noexcept {
    if (a.raw_ == 0) return Fixed{};
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    if (b.raw_ == 0 || a.infinite()) return signed_infinity(negative);
    if (b.infinite()) return Fixed{};
    // |a| / |b| in 32 bits: the integer part with one unsigned division, then F fraction bits
    // (one division, or shift and subtract when |b| is large; the remainder stays below
    // |b| < 2^31, so doubling it cannot overflow) and a rounding bit. No 64-bit division,
    // which 32-bit targets only have as a large library routine.
    const std::uint32_t n = magnitude(a.raw_), d = magnitude(b.raw_);
    std::uint32_t q = n / d, r = n % d;
    if (q >= (std::uint32_t(1) << (31 - F))) return signed_infinity(negative);
    if (d <= (std::uint32_t(1) << (32 - F))) {
      // r < d, so r · 2^F fits: the fraction is one more division (divisors up to 1.0 in
      // Q16.16, e.g. the total firing degree of a partition).
      const std::uint32_t shifted = r << F;
      q = (q << F) | (shifted / d);
      r = shifted % d;
    } else {
      for (int i = 0; i < F; ++i) {
        r <<= 1;
        q <<= 1;
        if (r >= d) {
          r -= d;
          q |= 1;
        }
      }
    }
    if ((r << 1) >= d) ++q;  // round half away from zero
    if (q >= static_cast<std::uint32_t>(kInfRaw)) return signed_infinity(negative);
    const raw_type m = static_cast<raw_type>(q);
    return make(negative ? -m : m);
  }

 public:
  /// For dividing several numbers by one d (the outputs of a weighted average by the firing
  /// total): quotient(n, d, reciprocal(d)) equals n / d and, for |d| <= 2^(33-F) LSB (2.0 in
  /// Q16.16), costs multiplies instead of divisions (tsk/wide.hpp).
  static constexpr std::uint32_t reciprocal(Fixed d) noexcept {
    return d.infinite() ? 0u : detail::reciprocal<F>(magnitude(d.raw_));
  }
  static constexpr Fixed quotient(Fixed n, Fixed d, std::uint32_t recip) noexcept {
    if (d.raw_ == kOneRaw) return n;
    if (recip == 0 || n.raw_ == 0 || n.infinite()) return n / d;
    const bool negative = (n.raw_ < 0) != (d.raw_ < 0);
    const auto m = static_cast<raw_type>(detail::quotient_with<F>(
        magnitude(n.raw_), magnitude(d.raw_), recip, static_cast<std::uint32_t>(kInfRaw)));
    return make(negative ? -m : m);
  }

  Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }
  Fixed& operator/=(Fixed b) noexcept { return *this = *this / b; }

  friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw_ >= b.raw_; }

 private:
  static constexpr raw_type saturate(std::int64_t v) noexcept {
    return v >= kInfRaw ? kInfRaw : (v <= -kInfRaw ? -kInfRaw : static_cast<raw_type>(v));
  }
  static constexpr std::uint32_t magnitude(raw_type v) noexcept {
    return v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
  }
  static constexpr Fixed make(raw_type raw) noexcept {
    Fixed x;
    x.raw_ = raw;
    return x;
  }
  static constexpr Fixed signed_infinity(bool negative) noexcept {
    return make(negative ? -kInfRaw : kInfRaw);
  }
  template <typename I>
  static constexpr raw_type from_integer(I v) noexcept {
    constexpr std::int64_t kLimit = std::int64_t(1) << (31 - F);  // |v| >= kLimit saturates
    if constexpr (std::is_signed_v<I>) {
      if (v < 0) {
        const auto s = static_cast<std::int64_t>(v);
        return s <= -kLimit ? -kInfRaw : static_cast<raw_type>(s * kOneRaw);
      }
    }
    const auto u = static_cast<std::uint64_t>(v);
    return u >= static_cast<std::uint64_t>(kLimit)
               ? kInfRaw
               : static_cast<raw_type>(static_cast<std::int64_t>(u) * kOneRaw);
  }
  static constexpr raw_type from_float(float v) noexcept {
    if (!(v == v)) return kInfRaw;
    const float scaled = v * static_cast<float>(kOneRaw);
    if (scaled >= 2147483648.0f) return kInfRaw;  // the float nearest kInfRaw is 2^31
    if (scaled <= -2147483648.0f) return -kInfRaw;
    // Below 2^23 a float has a fraction to round; above, it is an integer already.
    const float half = scaled < 0.0f ? -0.5f : 0.5f;
    const bool fraction = scaled < 8388608.0f && scaled > -8388608.0f;
    // |scaled| < 2^31 here, so a 32-bit conversion (not a 64-bit one) holds it.
    const raw_type r = static_cast<raw_type>(fraction ? scaled + half : scaled);
    return r < -kInfRaw ? -kInfRaw : r;
  }
  static constexpr raw_type from_double(double v) noexcept {
    if (!(v == v)) return kInfRaw;
    const double scaled = v * static_cast<double>(kOneRaw);
    if (scaled >= static_cast<double>(kInfRaw)) return kInfRaw;
    if (scaled <= -static_cast<double>(kInfRaw)) return -kInfRaw;
    return static_cast<raw_type>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
  }

  raw_type raw_ = 0;
};

/// Q16.16: 16 integer bits with sign, 16 fractional bits.
using q16_16 = Fixed<16>;

namespace detail {

// 2^y in Q(F), rounded; saturates to +infinity, underflows to 0. y = k + f with k = floor(y)
// and f in [0, 1); 2^f = e^t, t = f ln 2, from its degree-7 Taylor polynomial in Q30
// (remainder < 1.4e-6 relative), then scaled by 2^k with rounding: within 1 LSB of 2^y.
template <int F>
constexpr Fixed<F> exp2(Fixed<F> y) noexcept {
  using X = Fixed<F>;
  if (y.infinite()) return y.raw() > 0 ? y : X{};
  const std::int64_t k = static_cast<std::int64_t>(y.raw()) >> F;  // floor
  const std::int64_t f = (static_cast<std::int64_t>(y.raw()) - k * X::kOneRaw) << (30 - F);
  constexpr std::int64_t kLn2Q30 = 744261118;  // ln 2 · 2^30
  constexpr std::int64_t kInvFactorial[8] = {1073741824, 1073741824, 536870912, 178956971,
                                             44739243,   8947849,    1491308,   213044};
  const std::int64_t t = (f * kLn2Q30) >> 30;
  std::int64_t p = kInvFactorial[7];
  for (int n = 6; n >= 0; --n) p = kInvFactorial[n] + ((p * t) >> 30);
  // p = 2^f in Q30, in [1, 2); the result is p · 2^k in Q(F).
  const std::int64_t shift = 30 - F - k;
  if (shift <= 0) {
    if (-shift >= 31) return X::from_raw(X::kInfRaw);
    const std::int64_t v = p << (-shift);
    return X::from_raw(v >= X::kInfRaw ? X::kInfRaw : static_cast<std::int32_t>(v));
  }
  if (shift >= 62) return X{};
  const std::int64_t v = (p + (std::int64_t(1) << (shift - 1))) >> shift;
  return X::from_raw(v >= X::kInfRaw ? X::kInfRaw : static_cast<std::int32_t>(v));
}

// log2(x) for x > 0, in Q(F): the integer part from the leading bit, then F fraction bits by
// repeated squaring of the mantissa in Q30 (truncated: error below 1 LSB).
template <int F>
constexpr Fixed<F> log2(Fixed<F> x) noexcept {
  using X = Fixed<F>;
  if (x.raw() <= 0) return X::from_raw(-X::kInfRaw);
  if (x.infinite()) return x;
  int n = 0;  // floor(log2(raw))
  while ((std::int64_t(1) << (n + 1)) <= x.raw()) ++n;
  std::int64_t m = static_cast<std::int64_t>(x.raw()) << (30 - n);  // Q30 in [1, 2)
  std::int64_t frac = 0;
  for (int i = 0; i < F; ++i) {
    m = (m * m) >> 30;
    frac <<= 1;
    if (m >= (std::int64_t(2) << 30)) {
      m >>= 1;
      frac |= 1;
    }
  }
  return X::from_raw(
      static_cast<std::int32_t>(static_cast<std::int64_t>(n - F) * X::kOneRaw + frac));
}

}  // namespace detail

template <int F>
struct ScalarTraits<Fixed<F>> {
  using X = Fixed<F>;
  static constexpr bool finite(X x) noexcept { return !x.infinite(); }
  static constexpr bool nan(X) noexcept { return false; }
  static constexpr X abs(X x) noexcept { return x.raw() < 0 ? -x : x; }
  /// e^x = 2^(x log2 e), log2 e in Q30 for the product.
  static constexpr X exp(X x) noexcept {
    if (x.infinite()) return x.raw() > 0 ? x : X{};
    constexpr std::int64_t kLog2eQ30 = 1549082005;  // log2(e) · 2^30
    const std::int64_t y = (static_cast<std::int64_t>(x.raw()) * kLog2eQ30) >> 30;
    if (y >= X::kInfRaw) return X::from_raw(X::kInfRaw);
    if (y <= -X::kInfRaw) return X{};
    return detail::exp2(X::from_raw(static_cast<std::int32_t>(y)));
  }
  /// x^p for x >= 0 (the Bell's |(x - c)/w|^(2s)): 2^(p log2 x); 0^p is 0 for p > 0, 1 for
  /// p = 0 and +infinity for p < 0, as for std::pow.
  static constexpr X pow(X x, X p) noexcept {
    if (p.raw() == 0) return X(1);
    if (x.raw() <= 0) return p.raw() > 0 ? X{} : X::from_raw(X::kInfRaw);
    return detail::exp2(p * detail::log2(x));
  }
  static constexpr std::uint32_t reciprocal(X d) noexcept { return X::reciprocal(d); }
  static constexpr X quotient(X n, X d, std::uint32_t recip) noexcept {
    return X::quotient(n, d, recip);
  }
};

}  // namespace tsk

namespace std {

// What the engines read of numeric_limits: infinity() for open shoulders and unbounded ranges,
// min() as the smallest positive degree.
template <int F>
class numeric_limits<tsk::Fixed<F>> {
  using X = tsk::Fixed<F>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = true;
  static constexpr bool has_infinity = true;  // the saturated extremes
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr int digits = 31;
  static constexpr X min() noexcept { return X::from_raw(1); }
  static constexpr X max() noexcept { return X::from_raw(X::kInfRaw - 1); }
  static constexpr X lowest() noexcept { return X::from_raw(-(X::kInfRaw - 1)); }
  static constexpr X epsilon() noexcept { return X::from_raw(1); }
  static constexpr X infinity() noexcept { return X::from_raw(X::kInfRaw); }
};

}  // namespace std

#endif  // TSK_FIXED_HPP
