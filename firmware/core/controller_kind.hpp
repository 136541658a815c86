// core/controller_kind.hpp — the laws the firmware flies, in one table.
//
// The `ctrl` parameter and the telemetry's controller field carry a ControllerKind; the table
// gives each its name in a simulator profile (controller.kind; the simulator's LQR and pole
// placement both fly as state feedback) and the label a ground station shows. The parameter
// table's `ctrl` range, the station's controller list and `bicopter firmware` all read it.
#ifndef FW_CORE_CONTROLLER_KIND_HPP
#define FW_CORE_CONTROLLER_KIND_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fw {

enum class ControllerKind : std::uint8_t {
  Tsk = 0,            // control/tsk_law.hpp on the one-input partition engine
  Pid = 1,            // control/pid.hpp
  StateFeedback = 2,  // control/state_feedback.hpp (LQR, pole placement)
  Mamdani = 3,        // control/mamdani_law.hpp
  Tsk2 = 4,           // control/tsk2_law.hpp, the two-input TSK
  AdaptiveTsk = 5,    // control/adaptive_tsk_law.hpp: the TSK, its consequents adapted on line
  PdcTsk = 6          // control/pdc_law.hpp: a TSK of local state-feedback laws
};

struct ControllerName {
  ControllerKind kind;
  const char* name;   // as a simulator profile's controller.kind
  const char* label;  // as a person reads it
};

// In ControllerKind order, one row per kind.
inline constexpr ControllerName kControllerNames[] = {
    {ControllerKind::Tsk, "tsk", "TSK"},
    {ControllerKind::Pid, "pid", "PID"},
    {ControllerKind::StateFeedback, "state_feedback", "state feedback"},
    {ControllerKind::Mamdani, "mamdani", "Mamdani"},
    {ControllerKind::Tsk2, "tsk2", "two-input TSK"},
    {ControllerKind::AdaptiveTsk, "adaptive_tsk", "adaptive TSK"},
    {ControllerKind::PdcTsk, "pdc_tsk", "state-feedback TSK"},
};
inline constexpr std::size_t kControllerKinds =
    sizeof kControllerNames / sizeof kControllerNames[0];

constexpr bool rows_in_kind_order() noexcept {
  for (std::size_t i = 0; i < kControllerKinds; ++i) {
    if (static_cast<std::size_t>(kControllerNames[i].kind) != i) return false;
  }
  return true;
}
static_assert(rows_in_kind_order(), "kControllerNames holds one row per kind, in kind order");

/// The row named `name` (a profile's controller.kind), nullptr when the firmware has no such law.
inline const ControllerName* find_controller(const char* name) noexcept {
  for (const ControllerName& c : kControllerNames) {
    if (std::strcmp(c.name, name) == 0) return &c;
  }
  return nullptr;
}

}  // namespace fw

#endif  // FW_CORE_CONTROLLER_KIND_HPP
