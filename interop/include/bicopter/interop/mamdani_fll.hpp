// bicopter/interop/mamdani_fll.hpp — any tsk::MamdaniEngine as a fuzzylite 6.0 FLL file.
//
// Write-only: the FLL reader (fll.hpp) takes Takagi–Sugeno models. The file reproduces the
// engine in fuzzylite: the same terms (height appended when it is not 1), rules with "not" and
// "with w", conjunction and implication Minimum or AlgebraicProduct, aggregation Maximum,
// UnboundedSum or AlgebraicSum, "defuzzifier: Centroid <resolution>", default = the fallback,
// lock-range = the input clamp. fuzzylite fires rules at degree >= 1e-6, which FLL cannot
// change, so an engine reproduces fuzzylite exactly when its firing threshold is 1e-6. One
// difference remains by design: where fired rules aggregate to a set that is 0 at every sample,
// fuzzylite returns nan and the engine its fallback.
#ifndef BICOPTER_INTEROP_MAMDANI_FLL_HPP
#define BICOPTER_INTEROP_MAMDANI_FLL_HPP

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"
#include "tsk.hpp"

namespace bicopter::interop {

/// Names for the FLL file: one per input, output, input term and output term (engine order).
struct MamdaniNames {
  std::string engine = "mamdani";
  std::vector<std::string> inputs, outputs, input_terms, output_terms;
};

namespace detail {

inline bool mamdani_fll_name_ok(const std::string& s) {
  static const char* const reserved[] = {"if", "then", "and", "or", "with", "is", "not", "any"};
  if (s.empty() || s.find_first_of(" \t\r\n#()") != std::string::npos) return false;
  for (const char* w : reserved) {
    if (s == w) return false;
  }
  return true;
}

inline std::string mamdani_fll_term(const std::string& name, const tsk::Term<double>& t) {
  const double p[4] = {t.a, t.b, t.c, t.d};
  std::string s = "  term: " + name + " " + tsk::to_string(t.shape);
  for (int i = 0; i < tsk::parameter_count(t.shape); ++i) s += " " + format_number(p[i]);
  if (t.height != 1.0) s += " " + format_number(t.height);
  return s + "\n";
}

inline const char* mamdani_fll_norm(bool product) {
  return product ? "AlgebraicProduct" : "Minimum";
}

inline const char* mamdani_fll_aggregation(tsk::Aggregation a) {
  switch (a) {
    case tsk::Aggregation::Maximum: return "Maximum";
    case tsk::Aggregation::Sum: return "UnboundedSum";
    case tsk::Aggregation::ProbabilisticSum: return "AlgebraicSum";
  }
  return "Maximum";
}

}  // namespace detail

/// The FLL text of a validated double-precision engine, or why it cannot be written.
template <typename Engine>
Expected<std::string> write_mamdani_fll(const Engine& e, const MamdaniNames& n) {
  const auto bad = [](const std::string& what) {
    return Expected<std::string>::fail({{"", 0, 0}, "cannot write FLL: " + what});
  };
  if (!e.valid()) return bad("the engine has not been validated");
  if (n.inputs.size() != e.num_inputs() || n.outputs.size() != e.num_outputs() ||
      n.input_terms.size() != e.num_input_terms() ||
      n.output_terms.size() != e.num_output_terms()) {
    return bad("one name per input, output and term is needed");
  }
  if (n.engine.find_first_of("\r\n#") != std::string::npos) return bad("engine name");
  for (const auto* names : {&n.inputs, &n.outputs, &n.input_terms, &n.output_terms}) {
    for (const std::string& s : *names) {
      if (!detail::mamdani_fll_name_ok(s)) return bad("'" + s + "' is not an FLL name");
    }
  }
  std::ostringstream o;
  o << "Engine: " << n.engine << "\n";
  for (std::size_t i = 0; i < e.num_inputs(); ++i) {
    const auto& in = e.input(static_cast<tsk::Index>(i));
    o << "InputVariable: " << n.inputs[i] << "\n  enabled: true\n  range: " << format_number(in.min)
      << " " << format_number(in.max) << "\n  lock-range: " << (in.clamp ? "true" : "false")
      << "\n";
    for (std::size_t t = 0; t < e.num_input_terms(); ++t) {
      const auto ti = static_cast<tsk::Index>(t);
      if (e.input_term_owner(ti) == i)
        o << detail::mamdani_fll_term(n.input_terms[t], e.input_term(ti));
    }
  }
  for (std::size_t v = 0; v < e.num_outputs(); ++v) {
    const auto& out = e.output(static_cast<tsk::Index>(v));
    o << "OutputVariable: " << n.outputs[v]
      << "\n  enabled: true\n  range: " << format_number(out.min) << " " << format_number(out.max)
      << "\n  lock-range: false\n  aggregation: "
      << detail::mamdani_fll_aggregation(out.aggregation) << "\n  defuzzifier: Centroid "
      << out.resolution << "\n  default: " << format_number(out.fallback)
      << "\n  lock-previous: false\n";
    for (std::size_t t = 0; t < e.num_output_terms(); ++t) {
      const auto ti = static_cast<tsk::Index>(t);
      if (e.output_term_owner(ti) == v) {
        o << detail::mamdani_fll_term(n.output_terms[t], e.output_term(ti));
      }
    }
  }
  o << "RuleBlock: rules\n  enabled: true\n  conjunction: "
    << detail::mamdani_fll_norm(e.conjunction() == tsk::Conjunction::Product)
    << "\n  disjunction: none\n  implication: "
    << detail::mamdani_fll_norm(e.implication() == tsk::Implication::Product)
    << "\n  activation: General\n";
  for (std::size_t r = 0; r < e.num_rules(); ++r) {
    const auto& rule = e.rule(static_cast<tsk::Index>(r));
    o << "  rule: if";
    for (std::size_t k = 0; k < rule.num_conditions; ++k) {
      const tsk::Condition& c = rule.conditions[k];
      o << (k == 0 ? " " : " and ") << n.inputs[e.input_term_owner(c.term)]
        << (c.negated ? " is not " : " is ") << n.input_terms[c.term];
    }
    o << " then";
    bool first = true;
    for (std::size_t v = 0; v < e.num_outputs(); ++v) {
      if (rule.conclusions[v] == tsk::kNoIndex) continue;
      o << (first ? " " : " and ") << n.outputs[v] << " is " << n.output_terms[rule.conclusions[v]];
      first = false;
    }
    if (rule.weight != 1.0) o << " with " << format_number(rule.weight);
    o << "\n";
  }
  Expected<std::string> text;
  text.value = o.str();
  return text;
}

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_MAMDANI_FLL_HPP
