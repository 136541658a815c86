// The control cycle, compiled for the firmware's engine scalars: float, and Q16.16 for targets
// without an FPU.
#include "control_cycle.hpp"

namespace fw {

template class BasicControlCycle<float>;
template class BasicControlCycle<tsk::q16_16>;

}  // namespace fw
