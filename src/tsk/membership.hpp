// tsk/membership.hpp — membership functions: exact formulas, defined everywhere.
//
// A Term is a plain value (shape + four parameters + height), so models can be written as
// constants, copied into flash and compared bit for bit. membership() is a pure function of the
// term and x. For finite x and a term that passed validate_term(), it returns a value in
// [0, height] and never NaN: degenerate parameters (equal breakpoints, zero width) give crisp
// steps or spikes instead of 0/0. The formulas follow fuzzylite 6.0 (the tests check them
// against it), with height h multiplying every shape:
//
//   Triangle  a b c     0 for x<a or x>c; 1 at x=b; (x-a)/(b-a) for x<b; (c-x)/(c-b) for x>b.
//                       a=-inf (c=+inf) makes the left (right) side constant 1.
//   Trapezoid a b c d   0 for x<a or x>d; (x-a)/(b-a) for x<b; 1 for b<=x<=c; (d-x)/(d-c) for
//                       c<x<d. Open shoulders: a=b=-inf (left) or c=d=+inf (right).
//   Rectangle s e       1 for s<=x<=e, else 0.
//   Gaussian  m sd      exp(-((x-m)/sd)^2 / 2); sd=0: 1 at x=m, else 0.
//   Bell      c w s     1 / (1 + |(x-c)/w|^(2s)); w=0 takes |(x-c)/w| as 0 at x=c, inf elsewhere
//                       (for s>0: 1 at the centre, 0 elsewhere).
//   Sigmoid   i s       1 / (1 + exp(-s(x-i))).
//   SShape    s e       0 for x<=s; 2t^2 up to the midpoint; 1-2(1-t)^2 up to e; 1 beyond,
//                       with t=(x-s)/(e-s); s=e is a step (0 at x<=s, 1 above).
//   ZShape    s e       1 - SShape(s, e).
//   PiShape   a b c d   SShape(a, b)(x) * ZShape(c, d)(x).
//   Ramp      s e       s<e: 0 for x<=s, 1 for x>=e, linear between; s>e: mirrored; s=e: 0.
#ifndef TSK_MEMBERSHIP_HPP
#define TSK_MEMBERSHIP_HPP

#include <cmath>
#include <cstdint>
#include <limits>

#include "tsk/scalar.hpp"
#include "tsk/status.hpp"

namespace tsk {

enum class Shape : std::uint8_t {
  Triangle,
  Trapezoid,
  Rectangle,
  Gaussian,
  Bell,
  Sigmoid,
  SShape,
  ZShape,
  PiShape,
  Ramp,
};

constexpr const char* to_string(Shape s) noexcept {
  switch (s) {
    case Shape::Triangle: return "Triangle";
    case Shape::Trapezoid: return "Trapezoid";
    case Shape::Rectangle: return "Rectangle";
    case Shape::Gaussian: return "Gaussian";
    case Shape::Bell: return "Bell";
    case Shape::Sigmoid: return "Sigmoid";
    case Shape::SShape: return "SShape";
    case Shape::ZShape: return "ZShape";
    case Shape::PiShape: return "PiShape";
    case Shape::Ramp: return "Ramp";
  }
  return "Unknown";
}

/// Number of parameters each shape uses (the others are ignored and kept at 0).
constexpr int parameter_count(Shape s) noexcept {
  switch (s) {
    case Shape::Triangle: return 3;
    case Shape::Trapezoid: return 4;
    case Shape::Rectangle: return 2;
    case Shape::Gaussian: return 2;
    case Shape::Bell: return 3;
    case Shape::Sigmoid: return 2;
    case Shape::SShape: return 2;
    case Shape::ZShape: return 2;
    case Shape::PiShape: return 4;
    case Shape::Ramp: return 2;
  }
  return 0;
}

template <typename T>
struct Term {
  Shape shape = Shape::Triangle;
  T a = 0, b = 0, c = 0, d = 0;  ///< parameters in the order of the table above
  T height = 1;
};

template <typename T>
constexpr T infinity() noexcept {
  return std::numeric_limits<T>::infinity();
}

// Constructors, named after the shapes. They only store; validate_term() checks.
template <typename T>
constexpr Term<T> triangle(T a, T b, T c, T h = 1) noexcept {
  return {Shape::Triangle, a, b, c, 0, h};
}
template <typename T>
constexpr Term<T> trapezoid(T a, T b, T c, T d, T h = 1) noexcept {
  return {Shape::Trapezoid, a, b, c, d, h};
}
/// 1 for x <= c, falling to 0 at d: a trapezoid open to the left.
template <typename T>
constexpr Term<T> left_shoulder(T c, T d, T h = 1) noexcept {
  return {Shape::Trapezoid, -infinity<T>(), -infinity<T>(), c, d, h};
}
/// Rising from 0 at a to 1 at b, then 1 for all x >= b: a trapezoid open to the right.
template <typename T>
constexpr Term<T> right_shoulder(T a, T b, T h = 1) noexcept {
  return {Shape::Trapezoid, a, b, infinity<T>(), infinity<T>(), h};
}
template <typename T>
constexpr Term<T> rectangle(T start, T end, T h = 1) noexcept {
  return {Shape::Rectangle, start, end, 0, 0, h};
}
template <typename T>
constexpr Term<T> gaussian(T mean, T sd, T h = 1) noexcept {
  return {Shape::Gaussian, mean, sd, 0, 0, h};
}
template <typename T>
constexpr Term<T> bell(T center, T width, T slope, T h = 1) noexcept {
  return {Shape::Bell, center, width, slope, 0, h};
}
template <typename T>
constexpr Term<T> sigmoid(T inflection, T slope, T h = 1) noexcept {
  return {Shape::Sigmoid, inflection, slope, 0, 0, h};
}
template <typename T>
constexpr Term<T> s_shape(T start, T end, T h = 1) noexcept {
  return {Shape::SShape, start, end, 0, 0, h};
}
template <typename T>
constexpr Term<T> z_shape(T start, T end, T h = 1) noexcept {
  return {Shape::ZShape, start, end, 0, 0, h};
}
template <typename T>
constexpr Term<T> pi_shape(T bottom_left, T top_left, T top_right, T bottom_right,
                           T h = 1) noexcept {
  return {Shape::PiShape, bottom_left, top_left, top_right, bottom_right, h};
}
template <typename T>
constexpr Term<T> ramp(T start, T end, T h = 1) noexcept {
  return {Shape::Ramp, start, end, 0, 0, h};
}

namespace detail {

// True when the rising edge [a, b] and the falling edge [c, d] have finite widths wherever both
// ends are finite, so (x - a) / (b - a) can neither overflow nor become inf / inf.
template <typename T>
constexpr bool edges_ok(T a, T b, T c, T d) noexcept {
  const bool rise = !(finite(a) && finite(b)) || finite(b - a);
  const bool fall = !(finite(c) && finite(d)) || finite(d - c);
  return rise && fall;
}

// S-curve from 0 at s to 1 at e; s == e is a step without any division.
template <typename T>
constexpr T s_curve(T x, T s, T e) noexcept {
  if (x <= s) return T(0);
  if (x >= e) return T(1);
  const T t = (x - s) / (e - s);  // s < x < e, so e - s > 0 (finite: validate_term checks)
  if (x <= s + (e - s) / T(2)) return T(2) * t * t;
  const T u = T(1) - t;
  return T(1) - T(2) * u * u;
}

}  // namespace detail

/// Membership degree of x in term t (see the table at the top of this file).
template <typename T>
constexpr T membership(const Term<T>& t, T x) noexcept {
  const T h = t.height;
  switch (t.shape) {
    case Shape::Triangle:
      if (x < t.a || x > t.c) return T(0);
      if (x == t.b) return h;
      if (x < t.b) return t.a == -infinity<T>() ? h : h * ((x - t.a) / (t.b - t.a));
      return t.c == infinity<T>() ? h : h * ((t.c - x) / (t.c - t.b));
    case Shape::Trapezoid:
      if (x < t.a || x > t.d) return T(0);
      if (x < t.b) return t.a == -infinity<T>() ? h : h * ((x - t.a) / (t.b - t.a));
      if (x <= t.c) return h;
      if (x < t.d) return t.d == infinity<T>() ? h : h * ((t.d - x) / (t.d - t.c));
      return T(0);  // x == d (a finite right edge) with c < d
    case Shape::Rectangle: return (x >= t.a && x <= t.b) ? h : T(0);
    case Shape::Gaussian: {
      if (t.b == T(0)) return x == t.a ? h : T(0);
      const T z = (x - t.a) / t.b;
      return h * ScalarTraits<T>::exp(-(z * z) / T(2));
    }
    case Shape::Bell: {
      // Zero width is the limit w -> 0: |x - c| / w is 0 at the centre and inf elsewhere.
      const T z =
          t.b == T(0) ? (x == t.a ? T(0) : infinity<T>()) : ScalarTraits<T>::abs((x - t.a) / t.b);
      return h * (T(1) / (T(1) + ScalarTraits<T>::pow(z, T(2) * t.c)));
    }
    case Shape::Sigmoid:
      if (t.b == T(0)) return h / T(2);  // avoids 0 * inf when x - i overflows
      return h * (T(1) / (T(1) + ScalarTraits<T>::exp(-t.b * (x - t.a))));
    case Shape::SShape: return h * detail::s_curve(x, t.a, t.b);
    case Shape::ZShape: return h * (T(1) - detail::s_curve(x, t.a, t.b));
    case Shape::PiShape:
      return h * detail::s_curve(x, t.a, t.b) * (T(1) - detail::s_curve(x, t.c, t.d));
    case Shape::Ramp:
      if (t.a == t.b) return T(0);
      if (t.a < t.b) {
        if (x <= t.a) return T(0);
        if (x >= t.b) return h;
        return h * ((x - t.a) / (t.b - t.a));
      }
      if (x >= t.a) return T(0);
      if (x <= t.b) return h;
      return h * ((t.a - x) / (t.a - t.b));
  }
  return T(0);
}

/// Checks a term's parameters: no NaN, breakpoints ascending where the shape needs it, widths
/// non-negative, height in [0, 1]. Infinite parameters are allowed only as open shoulders.
template <typename T>
constexpr Status validate_term(const Term<T>& t) noexcept {
  using detail::finite;
  using detail::nan;
  if (!finite(t.height) || t.height < T(0) || t.height > T(1)) return Status::InvalidParameter;
  const int n = parameter_count(t.shape);
  if (n == 0) return Status::UnsupportedTerm;
  const T p[4] = {t.a, t.b, t.c, t.d};
  for (int i = 0; i < n; ++i) {
    if (nan(p[i])) return Status::InvalidParameter;
  }
  switch (t.shape) {
    case Shape::Triangle:
      if (!finite(t.b)) return Status::InvalidParameter;  // the peak must be a real point
      if (!(t.a <= t.b && t.b <= t.c)) return Status::UnsortedParameters;
      return detail::edges_ok(t.a, t.b, t.b, t.c) ? Status::Ok : Status::InvalidParameter;
    case Shape::Trapezoid:
      if (!(t.a <= t.b && t.b <= t.c && t.c <= t.d)) return Status::UnsortedParameters;
      // Inner corners are infinite only as open shoulders (b = a = -inf, c = d = +inf).
      if (t.b == infinity<T>() || t.c == -infinity<T>()) return Status::InvalidParameter;
      return detail::edges_ok(t.a, t.b, t.c, t.d) ? Status::Ok : Status::InvalidParameter;
    case Shape::Rectangle:
      if (!finite(t.a) || !finite(t.b)) return Status::InvalidParameter;
      return t.a <= t.b ? Status::Ok : Status::UnsortedParameters;
    case Shape::SShape:
    case Shape::ZShape:
      // The S-curve needs a finite span e - s: an overflowing one would bend it below 0.
      if (!finite(t.b - t.a)) return Status::InvalidParameter;
      return t.a <= t.b ? Status::Ok : Status::UnsortedParameters;
    case Shape::PiShape:
      if (!finite(t.b - t.a) || !finite(t.d - t.c)) return Status::InvalidParameter;
      return (t.a <= t.b && t.c <= t.d) ? Status::Ok : Status::UnsortedParameters;
    case Shape::Gaussian:
    case Shape::Bell:
      for (int i = 0; i < n; ++i) {
        if (!finite(p[i])) return Status::InvalidParameter;
      }
      return t.b >= T(0) ? Status::Ok : Status::InvalidParameter;
    case Shape::Sigmoid:
      return (finite(t.a) && finite(t.b)) ? Status::Ok : Status::InvalidParameter;
    case Shape::Ramp:
      return (finite(t.a) && finite(t.b) && finite(t.b - t.a)) ? Status::Ok
                                                               : Status::InvalidParameter;
  }
  return Status::UnsupportedTerm;
}

/// Closed interval [lo, hi] outside which the membership is 0 (may be infinite).
template <typename T>
struct Support {
  T lo, hi;
};

template <typename T>
constexpr Support<T> support(const Term<T>& t) noexcept {
  const T inf = infinity<T>();
  switch (t.shape) {
    case Shape::Triangle: return {t.a, t.c};
    case Shape::Trapezoid: return {t.a, t.d};
    case Shape::Rectangle: return {t.a, t.b};
    case Shape::Gaussian: return t.b == T(0) ? Support<T>{t.a, t.a} : Support<T>{-inf, inf};
    case Shape::Bell:
      return (t.b == T(0) && t.c > T(0)) ? Support<T>{t.a, t.a} : Support<T>{-inf, inf};
    case Shape::Sigmoid: return {-inf, inf};
    case Shape::SShape: return {t.a, inf};
    case Shape::ZShape: return {-inf, t.b};
    case Shape::PiShape: return {t.a, t.d};
    case Shape::Ramp:
      if (t.a == t.b) return {t.a, t.a};
      return t.a < t.b ? Support<T>{t.a, inf} : Support<T>{-inf, t.a};
  }
  return {-inf, inf};
}

}  // namespace tsk

#endif  // TSK_MEMBERSHIP_HPP
