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
  // The ranges of control::valid(AdaptiveSettings), one key at a time.
  const std::string k = prefix + ".";
  check_range(issues, k + "gain_pct_per_deg", p.gain_pct_per_deg, 0.0, 1e3, "%/deg");
  check_range(issues, k + "lambda_per_s", p.lambda_per_s, 0.0, 1e3, "1/s");
  check_range(issues, k + "dead_zone_deg_s", p.dead_zone_deg_s, 0.0, 1e4, "deg/s");
  check_range(issues, k + "leakage_per_s", p.leakage_per_s, 0.0, 1e3, "1/s");
  check_range(issues, k + "lo_pct", p.lo_pct, -100.0, 0.0, "%");
  check_range(issues, k + "hi_pct", p.hi_pct, 0.0, 100.0, "%");
}

}  // namespace sim
