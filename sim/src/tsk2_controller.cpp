#include "sim/tsk2_controller.hpp"

namespace sim {

namespace interop = bicopter::interop;

void validate(const Tsk2Params& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "rate_filter_s", p.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, k + "integral_limit_deg_s", p.integral_limit_deg_s, 0.0, 1e4, "deg·s");
  check_range(issues, k + "integral_band_deg", p.integral_band_deg, 0.0, 1e9, "deg");
}

std::unique_ptr<Tsk2Controller> Tsk2Controller::create(const interop::Model& m, const Tsk2Params& p,
                                                       Issues& issues) {
  const std::size_t before = issues.size();
  validate(p, issues);
  if (issues.size() != before) return nullptr;
  auto c = std::unique_ptr<Tsk2Controller>(new Tsk2Controller());
  if (!build_tsk2_engine(m, c->law_.engine(), issues)) return nullptr;
  control::TskSettings<double> settings{
      p.rate_filter_s, p.integral_limit_deg_s, p.integral_band_deg, {}};
  for (std::size_t o = 0; o < 2; ++o)
    settings.fallback_pct[o] = c->law_.engine().output(static_cast<tsk::Index>(o)).fallback;
  c->law_.configure(settings);  // keeps the engine, resets the signals
  return c;
}

std::unique_ptr<Controller> Tsk2Controller::clone() const {
  auto copy = std::unique_ptr<Tsk2Controller>(new Tsk2Controller(*this));
  copy->reset();
  return copy;
}

}  // namespace sim
