// sim/units.hpp — the simulator's names for control/units.hpp (degrees meet radians there).
#ifndef SIM_UNITS_HPP
#define SIM_UNITS_HPP

#include "control/units.hpp"

namespace sim {

constexpr double kPi = control::kPi<double>;
constexpr double kGravity_m_s2 = control::kGravity_m_s2<double>;

using control::deg_to_rad;
using control::rad_to_deg;

}  // namespace sim

#endif  // SIM_UNITS_HPP
