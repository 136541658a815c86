#include "sim/tsk_controller.hpp"

#include <cmath>

#include "bicopter/interop/evaluate.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/tsk2_controller.hpp"

namespace sim {

namespace interop = bicopter::interop;

std::unique_ptr<TskController> TskController::create(const TskModel& m, Issues& issues) {
  return create(to_fuzzy_model(m), issues);
}

namespace {

// The engine for a model with premises on the first `premise_inputs` inputs (the one-input TSK:
// e; the two-input TSK: e and ė), each clamped into its Range as the firmware does.
template <typename Engine>
bool build_engine(const interop::Model& m, Engine& engine, std::size_t premise_inputs,
                  Issues& issues) {
  const std::size_t before = issues.size();
  if (m.inputs.size() < premise_inputs || m.inputs.size() > Engine::max_inputs) {
    issues.push_back({"model", "needs " + std::to_string(premise_inputs) +
                                   " to 3 inputs (e [deg], then de [deg/s], ie [deg·s]); it has " +
                                   std::to_string(m.inputs.size())});
  }
  if (m.outputs.size() != 2) {
    issues.push_back({"model", "needs 2 outputs (rotor 1, rotor 2 duty-%); it has " +
                                   std::to_string(m.outputs.size())});
  }
  for (std::size_t i = 0; i < premise_inputs && i < m.inputs.size(); ++i) {
    if (!(m.inputs[i].max > m.inputs[i].min)) {
      // Input 0's key is the TOML model's, so the message points at its line.
      issues.push_back({i == 0 ? std::string("model.input_range_deg") : "model." + m.inputs[i].name,
                        "must be [min, max] with min < max"});
    }
  }
  if (issues.size() != before) return false;
  auto spec = interop::make_spec(m);
  if (!spec) {
    issues.push_back({"model", spec.error.message});
    return false;
  }
  // Every rule of positive degree fires (the engine's default, as in the firmware), the premise
  // inputs stay in their Range (the firmware clamps them), and a model with no default duty
  // falls back to the TOML model's default, 50 %.
  spec.value->firing_threshold = 0.0;
  for (std::size_t i = 0; i < premise_inputs; ++i) spec.value->inputs[i].clamp = true;
  for (std::size_t o = 0; o < 2; ++o) {
    const double d = m.outputs[o].default_value;
    spec.value->outputs[o].fallback = std::isfinite(d) ? d : TskModel{}.fallback_duty_pct[o];
  }
  if (spec.value->terms.size() > Engine::max_terms ||
      spec.value->rules.size() > Engine::max_rules) {
    issues.push_back({"rule", "a model needs at most " + std::to_string(Engine::max_terms) +
                                  " terms and " + std::to_string(Engine::max_rules) +
                                  " rules; it has " + std::to_string(spec.value->terms.size()) +
                                  " and " + std::to_string(spec.value->rules.size())});
    return false;
  }
  engine = Engine{};
  const tsk::Status s = interop::build_engine(*spec.value, engine);
  if (s != tsk::Status::Ok) {
    issues.push_back(
        {"rule", std::string("the rule base does not validate: ") + tsk::to_string(s)});
    return false;
  }
  return true;
}

}  // namespace

bool build_tsk_engine(const interop::Model& m, TskEngine& engine, Issues& issues) {
  return build_engine(m, engine, 1, issues);
}

bool build_tsk2_engine(const interop::Model& m, Tsk2Engine& engine, Issues& issues) {
  const std::size_t before = issues.size();
  for (const interop::RuleBlock& b : m.blocks) {
    for (std::size_t r = 0; r < b.rules.size(); ++r) {
      const std::vector<interop::Proposition>& a = b.rules[r].antecedent;
      const bool grid = a.size() == 2 && a[0].input == 0 && a[1].input == 1 && !a[0].any &&
                        !a[1].any && !a[0].negated && !a[1].negated;
      if (!grid) {
        issues.push_back({"rule", "rule " + std::to_string(r + 1) +
                                      ": a two-input TSK rule reads \"if e is A and de is B\""});
      }
    }
  }
  if (issues.size() != before) return false;
  control::Tsk2RuleBase<double> rules;
  if (!build_engine(m, rules, 2, issues)) return false;
  const tsk::Status s = engine.compile(rules);
  if (s != tsk::Status::Ok) {
    issues.push_back({"model", std::string("the terms of e and de must each be an ordered "
                                           "partition (only neighbours overlap): ") +
                                   tsk::to_string(s)});
    return false;
  }
  return true;
}

std::unique_ptr<TskController> TskController::create(const interop::Model& m, Issues& issues) {
  const std::size_t before = issues.size();
  check_range(issues, "model.rate_filter_s", m.signals.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, "model.integral_limit_deg_s", m.signals.integral_limit_deg_s, 0.0, 1e4,
              "deg·s");
  check_range(issues, "model.integral_band_deg", m.signals.integral_band_deg, 0.0, 1e9, "deg");
  if (issues.size() != before) return nullptr;
  auto c = std::unique_ptr<TskController>(new TskController());
  if (!build_tsk_engine(m, c->law_.engine(), issues)) return nullptr;
  control::TskSettings<double> settings{
      m.signals.rate_filter_s, m.signals.integral_limit_deg_s, m.signals.integral_band_deg, {}};
  for (std::size_t o = 0; o < 2; ++o)
    settings.fallback_pct[o] = c->law_.engine().output(static_cast<tsk::Index>(o)).fallback;
  c->law_.configure(settings);
  return c;
}

std::unique_ptr<Controller> TskController::clone() const {
  auto copy = std::unique_ptr<TskController>(new TskController(*this));
  copy->reset();
  return copy;
}

}  // namespace sim
