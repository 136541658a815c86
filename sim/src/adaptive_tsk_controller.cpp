#include "sim/adaptive_tsk_controller.hpp"

namespace sim {

std::unique_ptr<AdaptiveTskController> AdaptiveTskController::create(
    const bicopter::interop::Model& model, const AdaptiveParams& adaptation, Issues& issues) {
  const std::size_t before = issues.size();
  validate(adaptation, issues);
  const std::unique_ptr<TskController> fixed = TskController::create(model, issues);
  if (fixed == nullptr || issues.size() != before) return nullptr;
  auto c = std::unique_ptr<AdaptiveTskController>(new AdaptiveTskController());
  c->law_.configure(fixed->settings(), adaptation);
  c->law_.engine() = fixed->engine();
  return c;
}

std::unique_ptr<Controller> AdaptiveTskController::clone() const {
  auto copy = std::unique_ptr<AdaptiveTskController>(new AdaptiveTskController(*this));
  copy->reset();
  return copy;
}

void validate(const AdaptiveParams& p, Issues& issues, const std::string& prefix) {
  for (const AdaptiveKey& k : kAdaptiveKeys)
    check_range(issues, prefix + "." + k.name, p.*k.member, k.lo, k.hi, k.unit);
}

}  // namespace sim
