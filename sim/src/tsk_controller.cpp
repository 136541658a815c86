#include "sim/tsk_controller.hpp"

namespace sim {

std::unique_ptr<TskController> TskController::create(const TskModel& m, Issues& issues) {
  if (m.rules.empty() || m.rules.size() > kMaxTskRules) {
    issues.push_back({"rule", "a model needs 1 to " + std::to_string(kMaxTskRules) + " rules"});
    return nullptr;
  }
  const std::size_t before = issues.size();
  check_range(issues, "model.rate_filter_s", m.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, "model.integral_limit_deg_s", m.integral_limit_deg_s, 0.0, 1e4, "deg·s");
  check_range(issues, "model.integral_band_deg", m.integral_band_deg, 0.0, 1e9, "deg");
  if (!(m.input_max_deg > m.input_min_deg)) {
    issues.push_back({"model.input_range_deg", "must be [min, max] with min < max"});
  }
  if (issues.size() != before) return nullptr;

  auto c = std::unique_ptr<TskController>(new TskController(m));
  c->law_.configure({m.rate_filter_s,
                     m.integral_limit_deg_s,
                     m.integral_band_deg,
                     {m.fallback_duty_pct[0], m.fallback_duty_pct[1]}});
  TskEngine& e = c->law_.engine();
  const tsk::Index error = e.add_input({m.input_min_deg, m.input_max_deg, true});
  e.add_input();  // ė, appears in consequents only
  e.add_input();  // ∫e, appears in consequents only
  for (int o = 0; o < 2; ++o) {
    tsk::OutputOptions<double> out;
    out.fallback = m.fallback_duty_pct[o];
    e.add_output(out);
  }
  for (std::size_t i = 0; i < m.rules.size(); ++i) {
    const TskRule& r = m.rules[i];
    if (tsk::validate_term(r.term) != tsk::Status::Ok) {
      issues.push_back(
          {"rule." + std::to_string(i) + ".points_deg",
           std::string("bad membership function: ") + tsk::to_string(tsk::validate_term(r.term))});
      continue;
    }
    const tsk::Index t = e.add_term(error, r.term);
    const tsk::Index rule = e.add_rule();
    e.add_condition(rule, t);
    for (tsk::Index o = 0; o < 2; ++o) {
      const double* k = r.consequent[o];
      e.set_linear(rule, o, {k[1], k[2], k[3]}, k[0]);
    }
  }
  if (issues.size() != before) return nullptr;
  const tsk::Status s = e.validate();
  if (s != tsk::Status::Ok) {
    issues.push_back(
        {"rule", std::string("the rule base does not validate: ") + tsk::to_string(s)});
    return nullptr;
  }
  return c;
}

void TskController::reset() noexcept {
  law_.reset();
  status_ = ControllerStatus{};
}

RotorCommand TskController::update(double reference_rad, double measurement_rad,
                                   double dt_s) noexcept {
  const control::LawOutput<double> out = law_.update(reference_rad, measurement_rad, dt_s);
  const control::ErrorSignals<double>& s = law_.signals();
  return report(out, {s.error, s.rate, s.integral}, status_);
}

std::unique_ptr<Controller> TskController::clone() const {
  auto copy = std::unique_ptr<TskController>(new TskController(*this));
  copy->reset();
  return copy;
}

}  // namespace sim
