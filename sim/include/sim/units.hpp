// sim/units.hpp — the only place degrees meet radians. SI inside, degrees at the edges.
#ifndef SIM_UNITS_HPP
#define SIM_UNITS_HPP

namespace sim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.80665;

constexpr double deg_to_rad(double deg) noexcept { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) noexcept { return rad * (180.0 / kPi); }

}  // namespace sim

#endif  // SIM_UNITS_HPP
