// sim/pid_controller.hpp — the PID baseline on the differential pulse, in the discrete form used
// on microcontrollers (Åström & Hägglund, "Computer-Controlled Systems", ch. 8, positional form).
//
// Per sample k (T = dt, e = r − θ̂ and y = θ̂ in degrees):
//   P_k = Kp·e_k
//   D_k = Tf/(Tf + T)·D_{k−1} + Kd/(Tf + T)·(s_k − s_{k−1})     backward Euler of Kd·s/(Tf·s + 1)
//         s = e (derivative on error, default) or s = −y (on measurement: no kick on steps);
//         D_0 = 0 (no previous sample)
//   I_k = I_{k−1} + T·e_k                                        backward rectangle, ∫e in deg·s
//   v_k = P_k + Ki·I_k + D_k,  u_k = sat(v_k) to [u_lo, u_hi]
//   anti-windup "clamp":    if v_k is saturated and e_k pushes further into it, I_k = I_{k−1}
//               "backcalc": I_k += T/Tt·(u_k − v_k)/Ki  (the excess bleeds off with time Tt)
//               "none":     I_k kept (only the ±integral_limit bound applies)
//   then |I_k| ≤ integral_limit in every mode.
// Feed-forward: p1 = base1 + u, p2 = base2 − u (base duties per rotor). [u_lo, u_hi] is ±limit_us
// narrowed so that both rotors stay inside the command window: u never clips one rotor alone.
// Defaults are docs/plant.md §10's plausibility-check PID (6 µs/°, 3 µs/(°·s), 1.2 µs·s/°).
#ifndef SIM_PID_CONTROLLER_HPP
#define SIM_PID_CONTROLLER_HPP

#include <memory>
#include <string>

#include "sim/controller.hpp"
#include "sim/esc.hpp"
#include "sim/issue.hpp"

namespace sim {

enum class AntiWindup { Clamp, BackCalculation, None };
enum class DerivativeOn { Error, Measurement };

struct PidParams {
  double kp_us_per_deg = 6.0;
  double ki_us_per_deg_s = 3.0;
  double kd_us_s_per_deg = 1.2;
  double limit_us = 300.0;             ///< clamp on the differential output
  double integral_limit_deg_s = 30.0;  ///< hard bound on ∫e (all anti-windup modes)
  double rate_filter_s = 0.0;          ///< Tf of the derivative filter (0: raw difference)
  AntiWindup antiwindup = AntiWindup::Clamp;
  double tracking_time_s = 0.6;  ///< Tt of back-calculation (≈ √(Ti·Td) for the defaults)
  DerivativeOn derivative_on = DerivativeOn::Error;
  double base_duty_pct[2] = {50.0, 50.0};
};

/// The differential pulse range [lo, hi] µs that keeps base ± u inside [0, 100] % for both rotors
/// and inside ±limit_us (shared by the linear baselines).
struct DifferentialRange {
  double lo_us = 0.0;
  double hi_us = 0.0;
  double pct_per_us = 0.0;
};
DifferentialRange differential_range(const double base_duty_pct[2], double limit_us,
                                     const CommandWindow& w) noexcept;
/// base1 + u, base2 − u in duty-% (u already inside the range).
RotorCommand differential_command(const double base_duty_pct[2], double u_us,
                                  const DifferentialRange& r) noexcept;

class PidController final : public Controller {
 public:
  /// Returns nullptr and fills issues when a parameter is out of range.
  static std::unique_ptr<PidController> create(const PidParams& p, const CommandWindow& w,
                                               Issues& issues);
  const char* name() const noexcept override { return "pid"; }
  void reset() noexcept override;
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept override;
  ControllerStatus status() const noexcept override { return status_; }
  std::unique_ptr<Controller> clone() const override;

  /// The last unsaturated output v_k and its saturated value u_k [µs] (for tests and traces).
  double raw_output_us() const noexcept { return v_; }
  double output_us() const noexcept { return u_; }

 private:
  PidController(const PidParams& p, const CommandWindow& w);
  PidParams p_;
  DifferentialRange range_;
  double integral_ = 0.0;    ///< I [deg·s]
  double derivative_ = 0.0;  ///< D [µs]
  double previous_s_ = 0.0;
  bool has_previous_ = false;
  double v_ = 0.0, u_ = 0.0;
  ControllerStatus status_;
};

void validate(const PidParams& p, Issues& issues, const std::string& prefix = "controller.pid");

}  // namespace sim

#endif  // SIM_PID_CONTROLLER_HPP
