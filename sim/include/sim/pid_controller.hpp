// sim/pid_controller.hpp — a plain PID on the differential pulse, the baseline of
// plant-model.md §10's plausibility check (Kp = 6 µs/°, Ki = 3 µs/(°·s), Kd = 1.2 µs·s/°,
// clamp ±300 µs). Output u [µs] goes +u to rotor 1 and −u to rotor 2 around their base duties
// (the pulse pair p1 = base + u, p2 = base − u), converted to duty-% of the command window.
#ifndef SIM_PID_CONTROLLER_HPP
#define SIM_PID_CONTROLLER_HPP

#include <memory>
#include <string>

#include "sim/controller.hpp"
#include "sim/error_signals.hpp"
#include "sim/esc.hpp"
#include "sim/issue.hpp"

namespace sim {

struct PidParams {
  double kp_us_per_deg = 6.0;
  double ki_us_per_deg_s = 3.0;
  double kd_us_s_per_deg = 1.2;
  double limit_us = 300.0;             ///< clamp on the differential output
  double integral_limit_deg_s = 30.0;  ///< anti-windup clamp on ∫e
  double rate_filter_s = 0.0;          ///< first-order filter on ė
  double base_duty_pct[2] = {50.0, 50.0};
};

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

 private:
  PidController(const PidParams& p, const CommandWindow& w) : p_(p), window_(w) {}
  PidParams p_;
  CommandWindow window_;
  ErrorSignals signals_;
  ControllerStatus status_;
};

void validate(const PidParams& p, Issues& issues, const std::string& prefix = "controller.pid");

}  // namespace sim

#endif  // SIM_PID_CONTROLLER_HPP
