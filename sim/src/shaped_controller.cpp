#include "sim/shaped_controller.hpp"

#include <utility>

#include "sim/units.hpp"

namespace sim {

void validate(const ReferenceShaperParams& p, Issues& issues) {
  const std::string k = "controller.reference_shaper.";
  check_range(issues, k + "max_rate_deg_s", p.max_rate_deg_s, 0.0, 10000.0, "°/s");
  check_range(issues, k + "max_accel_deg_s2", p.max_accel_deg_s2, 0.0, 100000.0, "°/s²");
}

ShapedController::ShapedController(std::unique_ptr<Controller> inner,
                                   const ReferenceShaperParams& p)
    : inner_(std::move(inner)), params_(p) {
  shaper_.set_limits(deg_to_rad(p.max_rate_deg_s), deg_to_rad(p.max_accel_deg_s2));
}

void ShapedController::reset() noexcept {
  shaper_.reset();
  inner_->reset();
}

RotorCommand ShapedController::update(double reference_rad, double measurement_rad,
                                      double dt_s) noexcept {
  return inner_->update(shaper_.next(reference_rad, dt_s), measurement_rad, dt_s);
}

std::unique_ptr<Controller> ShapedController::clone() const {
  auto c = std::make_unique<ShapedController>(inner_->clone(), params_);
  c->shaper_ = shaper_;
  return c;
}

const Controller& unshaped(const Controller& c) noexcept {
  const auto* shaped = dynamic_cast<const ShapedController*>(&c);
  return shaped != nullptr ? shaped->inner() : c;
}

std::unique_ptr<Controller> with_reference_shaper(std::unique_ptr<Controller> c,
                                                  const ReferenceShaperParams& p) {
  if (c == nullptr || !(p.max_accel_deg_s2 > 0.0)) return c;
  return std::make_unique<ShapedController>(std::move(c), p);
}

}  // namespace sim
