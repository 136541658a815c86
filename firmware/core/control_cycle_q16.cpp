// The control cycle with the Q16.16 engine, for targets without an FPU (see control_cycle.cpp).
#include "control_cycle.hpp"

namespace fw {

template class BasicControlCycle<tsk::q16_16>;

}  // namespace fw
