// sim/shaped_controller.hpp — any controller flown behind the reference shaper
// (control/reference_shaper.hpp): the law sees the shaped reference, the metrics the raw one.
#ifndef SIM_SHAPED_CONTROLLER_HPP
#define SIM_SHAPED_CONTROLLER_HPP

#include <memory>

#include "control/reference_shaper.hpp"
#include "sim/controller.hpp"
#include "sim/issue.hpp"

namespace sim {

/// controller.reference_shaper: off while max_accel_deg_s2 is 0.
struct ReferenceShaperParams {
  double max_rate_deg_s = 0.0;    ///< V, 0: no rate bound
  double max_accel_deg_s2 = 0.0;  ///< U, 0: no shaper
};

void validate(const ReferenceShaperParams& p, Issues& issues);

class ShapedController : public Controller {
 public:
  ShapedController(std::unique_ptr<Controller> inner, const ReferenceShaperParams& p);
  const char* name() const noexcept override { return inner_->name(); }
  void reset() noexcept override;
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept override;
  ControllerStatus status() const noexcept override { return inner_->status(); }
  std::unique_ptr<Controller> clone() const override;
  const Controller& inner() const noexcept { return *inner_; }

 private:
  std::unique_ptr<Controller> inner_;
  ReferenceShaperParams params_;
  control::ReferenceShaper<double> shaper_;
};

/// The controller that runs the law: `c` itself, or the one behind its shaper.
const Controller& unshaped(const Controller& c) noexcept;

/// `c` behind the shaper when the parameters turn it on, else `c` itself.
std::unique_ptr<Controller> with_reference_shaper(std::unique_ptr<Controller> c,
                                                  const ReferenceShaperParams& p);

}  // namespace sim

#endif  // SIM_SHAPED_CONTROLLER_HPP
