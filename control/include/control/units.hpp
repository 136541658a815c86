// control/units.hpp — the only place degrees meet radians. SI inside, degrees at the edges.
#ifndef CONTROL_UNITS_HPP
#define CONTROL_UNITS_HPP

namespace control {

template <typename T>
inline constexpr T kPi = static_cast<T>(3.14159265358979323846);
template <typename T>
inline constexpr T kGravity_m_s2 = static_cast<T>(9.80665);

template <typename T>
constexpr T deg_to_rad(T deg) noexcept {
  return deg * (kPi<T> / T(180));
}
template <typename T>
constexpr T rad_to_deg(T rad) noexcept {
  return rad * (T(180) / kPi<T>);
}

/// True for a finite value (no NaN, no ±inf) without <cmath>'s double overloads.
template <typename T>
constexpr bool finite(T x) noexcept {
  return x - x == T(0);
}

/// x limited to [lo, hi] (as std::clamp: a NaN x comes back as NaN).
template <typename T>
constexpr T clamp(T x, T lo, T hi) noexcept {
  return x < lo ? lo : (hi < x ? hi : x);
}

}  // namespace control

#endif  // CONTROL_UNITS_HPP
