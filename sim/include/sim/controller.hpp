// sim/controller.hpp — the one interface every controller plugs into the loop through.
//
// Life cycle: build and validate once (each controller's factory returns Issues instead of a
// controller when its parameters are wrong), then reset() before a trial and update() once per
// control period. Controllers see the reference and the estimated angle only; they never read a
// clock, log or do I/O. Output: a duty in percent of the command window for each rotor.
#ifndef SIM_CONTROLLER_HPP
#define SIM_CONTROLLER_HPP

#include <memory>

namespace sim {

struct RotorCommand {
  double duty_pct[2] = {0.0, 0.0};
};

/// Plain telemetry: what the controller did on its last update.
struct ControllerStatus {
  double error_deg = 0.0;  ///< r − θ̂
  double error_rate_deg_s = 0.0;
  double error_integral_deg_s = 0.0;
  double raw_duty_pct[2] = {0.0, 0.0};  ///< before clamping to [0, 100]
  bool saturated = false;
  bool fallback = false;  ///< the inference fell back (no rule fired, non-finite input)
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const char* name() const noexcept = 0;
  virtual void reset() noexcept = 0;
  virtual RotorCommand update(double reference_rad, double measurement_rad,
                              double dt_s) noexcept = 0;
  virtual ControllerStatus status() const noexcept = 0;
  /// A fresh copy with the same configuration (one per Monte Carlo worker thread).
  virtual std::unique_ptr<Controller> clone() const = 0;
};

}  // namespace sim

#endif  // SIM_CONTROLLER_HPP
