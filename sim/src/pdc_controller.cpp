#include "sim/pdc_controller.hpp"

#include <limits>

#include "sim/linear_factory.hpp"

namespace sim {

void validate(const PdcParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  validate(p.near, issues, prefix);
  check_range(issues, k + "far_natural_freq_rad_s", p.far_natural_freq_rad_s, 0.1, 200.0, "rad/s");
  check_range(issues, k + "far_damping", p.far_damping, 0.05, 5.0, "");
  check_range(issues, k + "near_band_deg", p.near_band_deg, 0.0, 90.0, "deg");
  check_range(issues, k + "blend_deg", p.blend_deg, 0.01, 90.0, "deg");
  if (p.rules != 1 && p.rules != 3) {
    issues.push_back({k + "rules", "must be 1 or 3, got " + std::to_string(p.rules)});
  }
}

void pdc_partition(const PdcParams& p, control::PdcRules<double>& r) {
  if (p.rules == 1) {
    const double inf = std::numeric_limits<double>::infinity();
    r.terms = 1;
    r.term[0] = tsk::trapezoid(-inf, -inf, inf, inf);
    r.fallback_rule = 0;
    return;
  }
  const double a = p.near_band_deg, b = p.near_band_deg + p.blend_deg;
  r.terms = 3;
  r.term[0] = tsk::left_shoulder(-b, -a);
  r.term[1] = tsk::trapezoid(-b, -a, a, b);
  r.term[2] = tsk::right_shoulder(a, b);
  r.fallback_rule = 1;
}

PdcDesign design_pdc(const PdcParams& p, const DesignPlant& plant, double ts_s, Issues& issues) {
  PdcDesign d;
  d.near = design_state_feedback(p.near, plant, ts_s, issues);
  pdc_partition(p, d.rules);
  const Eigen::RowVectorXd* rule_k[3] = {&d.near.gains.k, &d.near.gains.k, &d.near.gains.k};
  if (p.rules == 3) {
    StateFeedbackParams far = p.near;
    far.natural_freq_rad_s = p.far_natural_freq_rad_s;
    far.damping = p.far_damping;
    d.far = design_state_feedback(far, plant, ts_s, issues);
    rule_k[0] = rule_k[2] = &d.far.gains.k;
  }
  d.rules.gains = static_cast<std::size_t>(d.near.gains.k.size());
  for (std::size_t i = 0; i < d.rules.terms; ++i) {
    const Eigen::RowVectorXd& k = *rule_k[i];
    for (Eigen::Index g = 0; g < k.size(); ++g) d.rules.gain[i][g] = k(g);
  }
  return d;
}

std::unique_ptr<PdcController> PdcController::create(const PdcParams& p, const DesignPlant& plant,
                                                     const CommandMapping& w, double ts_s,
                                                     Issues& issues) {
  auto c = std::unique_ptr<PdcController>(new PdcController());
  const auto design = [&] { return design_pdc(p, plant, ts_s, issues); };
  if (!validate_and_design(p, w, issues, design, c->design_)) return nullptr;
  if (build_pdc(c->design_.rules, c->law_.engine()) != tsk::Status::Ok) {
    issues.push_back({"controller.pdc_tsk", "the rule base does not build (gains not finite)"});
    return nullptr;
  }
  c->params_ = state_feedback_law(c->design_.near.gains, p.near.law);
  c->law_.configure(
      c->params_, differential_range(p.near.law.base_duty_pct, p.near.law.limit_us, w).pct_per_us);
  return c;
}

std::unique_ptr<Controller> PdcController::clone() const {
  auto copy = std::unique_ptr<PdcController>(new PdcController(*this));
  copy->reset();
  return copy;
}

}  // namespace sim
