// core/rotor_command.hpp — what the control cycle hands to the pulse map and the telemetry.
#ifndef FW_CORE_ROTOR_COMMAND_HPP
#define FW_CORE_ROTOR_COMMAND_HPP

#include <cstdint>

namespace fw {

/// Rotor commands in "duty-%" of the command window (the paper's unit; see control::PulseMap),
/// with the law's status: 0 = ok, otherwise the law's own code (tsk::Status for TSK, 1 for a
/// linear law that held its output on a non-finite input).
template <typename T>
struct BasicRotorCommand {
  T u1_pct = T(0);
  T u2_pct = T(0);
  std::uint8_t status = 0;
};
using RotorCommand = BasicRotorCommand<float>;

/// The laws the cycle can fly (the `ctrl` parameter and the telemetry's controller field).
enum class ControllerKind : std::uint8_t { Tsk = 0, Pid = 1, StateFeedback = 2 };

}  // namespace fw

#endif  // FW_CORE_ROTOR_COMMAND_HPP
