// core/units.hpp — unit conversions used at the edges (SI inside, degrees and µs outside).
#ifndef FW_CORE_UNITS_HPP
#define FW_CORE_UNITS_HPP

namespace fw {

constexpr float kPi = 3.14159265358979f;
constexpr float kDegPerRad = 180.0f / kPi;
constexpr float kRadPerDeg = kPi / 180.0f;
constexpr float kStandardGravity = 9.80665f;  // m/s² per g

constexpr float deg_to_rad(float deg) noexcept { return deg * kRadPerDeg; }
constexpr float rad_to_deg(float rad) noexcept { return rad * kDegPerRad; }

/// True for a finite float (no NaN, no ±inf) without <cmath>'s double overloads.
inline bool finite(float x) noexcept { return x - x == 0.0f; }

constexpr float clampf(float x, float lo, float hi) noexcept {
  return x < lo ? lo : (x > hi ? hi : x);
}

}  // namespace fw

#endif  // FW_CORE_UNITS_HPP
