// tsk/scalar.hpp — what the engines ask of their number type.
//
// The engines are templates over the scalar T. Besides + - * / and comparisons, they need the
// few operations below, taken through ScalarTraits<T> so that a type other than float/double
// (tsk::Fixed, tsk/fixed.hpp) supplies its own by specialising the traits:
//   finite(x), nan(x)        the input and output guards
//   abs, exp, pow            the Bell, Gaussian and Sigmoid memberships
//   reciprocal(d),           n / d for several n, with r = reciprocal(d) computed once:
//   quotient(n, d, r)        floating point multiplies by r = 1 / d; fixed point keeps an
//                            integer reciprocal that leaves each quotient exactly rounded
#ifndef TSK_SCALAR_HPP
#define TSK_SCALAR_HPP

#include <cmath>

namespace tsk {

template <typename T>
struct ScalarTraits {
  static constexpr bool finite(T x) noexcept { return std::isfinite(x); }
  static constexpr bool nan(T x) noexcept { return std::isnan(x); }
  static constexpr T abs(T x) noexcept { return std::fabs(x); }
  static constexpr T exp(T x) noexcept { return std::exp(x); }
  static constexpr T pow(T x, T p) noexcept { return std::pow(x, p); }
  static constexpr T reciprocal(T d) noexcept { return T(1) / d; }
  static constexpr T quotient(T n, T /*d*/, T inv) noexcept { return n * inv; }
};

namespace detail {

template <typename T>
constexpr bool finite(T x) noexcept {
  return ScalarTraits<T>::finite(x);
}
template <typename T>
constexpr bool nan(T x) noexcept {
  return ScalarTraits<T>::nan(x);
}

}  // namespace detail
}  // namespace tsk

#endif  // TSK_SCALAR_HPP
