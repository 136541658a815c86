// core/pid_law.hpp — the baseline PID, selectable instead of TSK.
//
// Differential form on the error e = r - theta (degrees): d = kp e + ki ∫e dt - kd theta_dot,
// u1 = base + d, u2 = base - d. The derivative acts on the measured rate (gyro), not on e,
// so reference steps do not kick; the integral is clamped (anti-windup) to the output limit.
// Defaults are docs/plant.md §10's plausibility PID (6 µs/°, 3 µs/(°·s), 1.2 µs·s/° per rotor,
// with kd raised to 3 %·s/° = 1.2 µs·s/°) in duty-% of the default 0.4 µs/% window, limited to
// the window (base ± 50 %).
#ifndef FW_CORE_PID_LAW_HPP
#define FW_CORE_PID_LAW_HPP

#include "rotor_command.hpp"
#include "units.hpp"

namespace fw {

struct PidGains {
  float kp = 15.0f;         // %/deg (6 µs/deg per rotor with the default pulse map)
  float ki = 7.5f;          // %/(deg s)
  float kd = 3.0f;          // % s/deg
  float base_pct = 50.0f;   // common-mode command (1300 µs with the default map)
  float limit_pct = 50.0f;  // |d| limit
};

class PidLaw {
 public:
  void set_gains(const PidGains& g) noexcept { gains_ = g; }
  const PidGains& gains() const noexcept { return gains_; }
  void reset() noexcept { integral_ = 0.0f; }

  RotorCommand update(float ref_rad, float theta_rad, float rate_rad_s, float dt_s) noexcept {
    const float e_deg = rad_to_deg(ref_rad - theta_rad);
    const float rate_dps = rad_to_deg(rate_rad_s);
    RotorCommand c;
    if (!finite(e_deg) || !finite(rate_dps)) {
      c.u1_pct = c.u2_pct = gains_.base_pct;
      c.status = 1;
      return c;
    }
    if (gains_.ki > 0.0f) {
      const float lim = gains_.limit_pct / gains_.ki;
      integral_ = clampf(integral_ + e_deg * dt_s, -lim, lim);
    }
    const float d = clampf(gains_.kp * e_deg + gains_.ki * integral_ - gains_.kd * rate_dps,
                           -gains_.limit_pct, gains_.limit_pct);
    c.u1_pct = gains_.base_pct + d;
    c.u2_pct = gains_.base_pct - d;
    return c;
  }

 private:
  PidGains gains_{};
  float integral_ = 0.0f;
};

}  // namespace fw

#endif  // FW_CORE_PID_LAW_HPP
