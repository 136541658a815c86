// fuzzy_model.cpp — see fuzzy_model.hpp.
#include "sim/fuzzy_model.hpp"

#include <cmath>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace sim {

namespace interop = bicopter::interop;

namespace {

// FLL and FIS need finite ranges; ė and ∫e are not clamped, so theirs only inform readers.
constexpr double kRateRangeDegS = 1000.0;
const double kDefaultFallbackPct = TskModel{}.fallback_duty_pct[0];

}  // namespace

interop::Term fuzzy_term(const std::string& name, const tsk::Term<double>& t) {
  interop::Term r;
  r.name = name;
  // Open shoulders are trapezoids with an infinite end, as fuzzylite writes them.
  r.kind =
      t.shape == tsk::Shape::Triangle ? interop::TermKind::Triangle : interop::TermKind::Trapezoid;
  r.params = t.shape == tsk::Shape::Triangle ? std::vector<double>{t.a, t.b, t.c}
                                             : std::vector<double>{t.a, t.b, t.c, t.d};
  if (t.height != 1.0) r.height = t.height;
  return r;
}

interop::Model to_fuzzy_model(const TskModel& m) {
  interop::Model f;
  f.name = m.name;
  f.description = m.description;
  f.signals = {m.rate_filter_s, m.integral_limit_deg_s, m.integral_band_deg};
  interop::InputVariable e;
  e.name = "e";
  e.min = m.input_min_deg;
  e.max = m.input_max_deg;
  e.lock_range = false;  // the controller clamps e into the Range itself (Octave has no LockRange)
  interop::InputVariable de;
  de.name = "de";
  de.min = -kRateRangeDegS;
  de.max = kRateRangeDegS;
  interop::InputVariable ie;
  ie.name = "ie";
  ie.min = -m.integral_limit_deg_s;
  ie.max = m.integral_limit_deg_s;
  interop::OutputVariable rotor[2];
  interop::RuleBlock block;
  for (int j = 0; j < 2; ++j) {
    rotor[j].name = j == 0 ? "rotor1" : "rotor2";
    rotor[j].min = 0.0;
    rotor[j].max = 100.0;
    // Written only when it is not the controller's own fallback (Octave has no Default key).
    if (m.fallback_duty_pct[j] != kDefaultFallbackPct)
      rotor[j].default_value = m.fallback_duty_pct[j];
  }
  for (std::size_t i = 0; i < m.rules.size(); ++i) {
    const TskRule& r = m.rules[i];
    e.terms.push_back(fuzzy_term(r.name, r.term));
    interop::Rule rule;
    rule.antecedent.push_back({0, i, false, false});
    for (std::size_t j = 0; j < 2; ++j) {
      const double* k = r.consequent[j];
      rotor[j].terms.push_back({r.name, interop::TermKind::Linear, {k[1], k[2], k[3], k[0]}, {}});
      rule.consequent.push_back({j, i});
    }
    block.rules.push_back(std::move(rule));
  }
  f.inputs = {std::move(e), std::move(de), std::move(ie)};
  f.outputs = {std::move(rotor[0]), std::move(rotor[1])};
  f.blocks.push_back(std::move(block));
  return f;
}

interop::Model load_fuzzy_model(const std::string& path, KeyPlaces* places) {
  if (!interop::format_of(path)) return to_fuzzy_model(load_tsk_model(path, places));
  auto m = interop::read_model_file(path);
  if (!m) {
    bicopter::Diagnostic d = m.error;
    if (d.place.file.empty()) d.place.file = path;
    throw bicopter::InputError({d});
  }
  return std::move(*m.value);
}

}  // namespace sim
