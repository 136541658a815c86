// The control cycle, compiled for the firmware's float engine. The Q16.16 cycle, for targets
// without an FPU, has a unit of its own (control_cycle_q16.cpp): a float target's image then
// carries none of its constants (GCC keeps a unit's unnamed constants in one section, so an
// instantiation's constants stay linked while any other's code is used).
#include "control_cycle.hpp"

namespace fw {

template class BasicControlCycle<float>;

}  // namespace fw
