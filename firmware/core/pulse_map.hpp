// core/pulse_map.hpp — rotor command (duty-%) to ESC pulse width (µs).
//
//   pulse_us = zero_us + u_pct * us_per_pct, clamped to [min_us, max_us]
//
// The paper's commands are "duty %" of an unstated window; its 90 %/10 % disturbance moved the
// bar only 3.8°, so the window is narrow (docs/plant.md §11). The defaults are the simulator's
// command window (docs/simulator.md, "The command window"): 0 % = 1280 µs, 100 % = 1320 µs,
// ±20 µs around the 1300 µs base pulse, so SIL and simulation see the same actuator. Widen it
// on the rig with `set` (disarmed). NaN commands map to min_us.
#ifndef FW_CORE_PULSE_MAP_HPP
#define FW_CORE_PULSE_MAP_HPP

#include "units.hpp"

namespace fw {

struct PulseMap {
  float zero_us = 1280.0f;  // pulse at 0 %
  float us_per_pct = 0.4f;  // slope: 100 % = 1320 µs
  float min_us = 1280.0f;   // lowest flying pulse (motors keep turning while armed)
  float max_us = 1320.0f;   // software output limit

  float pulse_us(float u_pct) const noexcept {
    const float p = zero_us + u_pct * us_per_pct;
    if (!(p >= min_us)) return min_us;  // also catches NaN
    return p > max_us ? max_us : p;
  }
};

}  // namespace fw

#endif  // FW_CORE_PULSE_MAP_HPP
