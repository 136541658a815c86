// sim/error_signals.hpp — e, a filtered ė and an anti-windup ∫e (control/error_signals.hpp).
#ifndef SIM_ERROR_SIGNALS_HPP
#define SIM_ERROR_SIGNALS_HPP

#include "control/error_signals.hpp"

namespace sim {

using ErrorSignals = control::ErrorSignals<double>;

}  // namespace sim

#endif  // SIM_ERROR_SIGNALS_HPP
