// core/rotor_command.hpp — what a control law hands to the pulse map.
#ifndef FW_CORE_ROTOR_COMMAND_HPP
#define FW_CORE_ROTOR_COMMAND_HPP

#include <cstdint>

namespace fw {

/// Rotor commands in "duty-%" of the command window (the paper's unit; see PulseMap), with the
/// law's status: 0 = ok, otherwise the law's own code (tsk::Status for TSK).
struct RotorCommand {
  float u1_pct = 0.0f;
  float u2_pct = 0.0f;
  std::uint8_t status = 0;
};

enum class ControllerKind : std::uint8_t { Tsk = 0, Pid = 1 };

}  // namespace fw

#endif  // FW_CORE_ROTOR_COMMAND_HPP
