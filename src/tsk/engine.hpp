// tsk/engine.hpp — the general Takagi–Sugeno–Kang engine.
//
// Inputs x_1..x_N, outputs y_1..y_M, rules r = 1..R of the form
//   IF x_i is [not] A AND x_j is [not] B ... THEN y_o = c_o0 + c_o1 x_1 + ... + c_oN x_N  (WITH
//   w_r)
// A rule's degree is w_r times the conjunction (minimum or product) of its conditions, where
// "is not A" has degree 1 - mu_A(x). Rules fire when their degree is > 0 and >= the firing
// threshold. Each output is the weighted average (or weighted sum) of the consequents of the
// rules that conclude on it.
//
// Capacities are template parameters; storage is inline (no heap); every call is noexcept.
// Build with add_*/set_*, then validate(); evaluate() before a successful validate() returns
// Status::NotValidated. Builder calls that fail return kNoIndex or a Status and record the first
// error, which validate() reports.
//
// Fallbacks: when an input is NaN or infinite every output takes its fallback value
// (Status::NonFiniteInput); when no rule fires for an output, or its value is not finite
// because a consequent overflowed, that output takes its fallback and the call reports
// NoRuleFired or NonFiniteOutput. Outputs are therefore always finite.
#ifndef TSK_ENGINE_HPP
#define TSK_ENGINE_HPP

#include <cstddef>
#include <initializer_list>

#include "tsk/membership.hpp"
#include "tsk/options.hpp"
#include "tsk/premises.hpp"
#include "tsk/status.hpp"

namespace tsk {

namespace detail {

/// Each output from its rules' summed degrees and degree-weighted values: the weighted average
/// (or sum), clamped if asked; the fallback, and the more severe status, where no rule fired or
/// the value is not finite.
template <typename T>
constexpr Status defuzzify(const T* weights, const T* sums, const OutputOptions<T>* options,
                           std::size_t count, T* outputs) noexcept {
  Status status = Status::Ok;
  auto worse = [&status](Status s) { status = s > status ? s : status; };
  for (std::size_t o = 0; o < count; ++o) {
    const OutputOptions<T>& out = options[o];
    if (!(weights[o] > T(0))) {
      outputs[o] = out.fallback;
      worse(Status::NoRuleFired);
      continue;
    }
    T y = out.defuzzifier == Defuzzifier::WeightedAverage ? sums[o] / weights[o] : sums[o];
    if (!finite(y)) {
      outputs[o] = out.fallback;
      worse(Status::NonFiniteOutput);
      continue;
    }
    outputs[o] = out.clamp ? clamp(y, out.min, out.max) : y;
  }
  return status;
}

}  // namespace detail

template <typename T, std::size_t MaxInputs, std::size_t MaxOutputs>
struct Rule {
  T weight = 1;
  std::uint8_t num_conditions = 0;
  Condition conditions[MaxInputs] = {};
  bool concludes[MaxOutputs] = {};                 ///< does the rule give a value for output o?
  T coefficients[MaxOutputs][MaxInputs + 1] = {};  ///< [o][0] constant, [o][1 + i] for x_i
};

template <typename T, std::size_t MaxInputs, std::size_t MaxOutputs, std::size_t MaxTerms,
          std::size_t MaxRules>
class Engine : public detail::RuleEngineCapacities<T, MaxInputs, MaxOutputs, MaxRules> {
  static_assert(MaxTerms > 0 && MaxTerms < kNoIndex, "the term capacity must fit Index");

 public:
  using RuleType = Rule<T, MaxInputs, MaxOutputs>;
  static constexpr std::size_t max_terms = MaxTerms;

  // ---- building ---------------------------------------------------------------------------

  constexpr Index add_input(const InputOptions<T>& options = {}) noexcept {
    return premises_.add_input(build_, options);
  }

  /// Adds a term on `input`; its index names it in rule conditions.
  constexpr Index add_term(Index input, const Term<T>& term) noexcept {
    return premises_.add_term(build_, input, term);
  }

  constexpr Index add_output(const OutputOptions<T>& options = {}) noexcept {
    if (num_outputs_ >= MaxOutputs) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    outputs_[num_outputs_] = options;
    return static_cast<Index>(num_outputs_++);
  }

  /// Adds an empty rule with weight w in [0, 1]; give it conditions and consequents next.
  constexpr Index add_rule(T weight = 1) noexcept {
    if (num_rules_ >= MaxRules) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    rules_[num_rules_].weight = weight;  // slots are only ever appended, so the rest is pristine
    return static_cast<Index>(num_rules_++);
  }

  /// Adds "input is [not] term" to the rule's conjunction.
  constexpr Status add_condition(Index rule, Index term, bool negated = false) noexcept {
    if (rule >= num_rules_ || term >= premises_.num_terms) {
      return build_.fail(Status::IndexOutOfRange);
    }
    return detail::add_condition<MaxInputs>(build_, rules_[rule], term, negated);
  }

  /// Zero-order consequent: y_output = value.
  constexpr Status set_constant(Index rule, Index output, T value) noexcept {
    return set_linear(rule, output, nullptr, 0, value);
  }

  /// First-order consequent: y_output = constant + sum_i coefficients[i] * x_i, one coefficient
  /// per input in the order the inputs were added (fewer means the rest are 0).
  constexpr Status set_linear(Index rule, Index output, std::initializer_list<T> coefficients,
                              T constant) noexcept {
    return set_linear(rule, output, coefficients.begin(), coefficients.size(), constant);
  }

  constexpr Status set_linear(Index rule, Index output, const T* coefficients, std::size_t count,
                              T constant) noexcept {
    if (rule >= num_rules_ || output >= num_outputs_) return build_.fail(Status::IndexOutOfRange);
    if (count > premises_.num_inputs) return build_.fail(Status::IndexOutOfRange);
    build_.changed();
    RuleType& r = rules_[rule];
    r.concludes[output] = true;
    T* c = r.coefficients[output];
    c[0] = constant;
    for (std::size_t i = 0; i < MaxInputs; ++i) c[1 + i] = i < count ? coefficients[i] : T(0);
    return Status::Ok;
  }

  constexpr void set_conjunction(Conjunction c) noexcept { build_.set(conjunction_, c); }

  /// Rules whose degree is below this do not fire (0 by default; fuzzylite uses 1e-6).
  constexpr void set_firing_threshold(T threshold) noexcept {
    build_.set(firing_threshold_, threshold);
  }

  /// Checks the whole definition; evaluation is possible only after it returned Ok.
  constexpr Status validate() noexcept {
    if (const Status s = build_.begin_validation(); s != Status::Ok) return s;
    if (const Status s =
            premises_.validate_rule_base(num_outputs_, num_rules_, firing_threshold_, conjunction_);
        s != Status::Ok) {
      return s;
    }
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      const Status s = detail::validate_output(outputs_[o]);
      if (s != Status::Ok) return s;
    }
    for (std::size_t r = 0; r < num_rules_; ++r) {
      const Status s = validate_rule(rules_[r]);
      if (s != Status::Ok) return s;
    }
    build_.valid = true;
    return Status::Ok;
  }

  // ---- evaluation -------------------------------------------------------------------------

  /// Evaluates the engine: `inputs` holds num_inputs() values, `outputs` receives num_outputs().
  constexpr Status evaluate(const T* inputs, T* outputs) const noexcept {
    if (!build_.valid)
      return detail::fall_back(outputs, outputs_, num_outputs_, Status::NotValidated);
    T x[MaxInputs] = {};
    T mu[MaxTerms] = {};
    if (!premises_.fuzzify(inputs, x, mu))
      return detail::fall_back(outputs, outputs_, num_outputs_, Status::NonFiniteInput);

    T weights[MaxOutputs] = {};
    T sums[MaxOutputs] = {};
    for (std::size_t r = 0; r < num_rules_; ++r) {
      const RuleType& rule = rules_[r];
      const T w = rule.weight * detail::antecedent(rule, mu, conjunction_);
      if (!detail::fires(w, firing_threshold_)) continue;
      for (std::size_t o = 0; o < num_outputs_; ++o) {
        if (!rule.concludes[o]) continue;
        const T* c = rule.coefficients[o];
        T z = c[0];
        for (std::size_t i = 0; i < premises_.num_inputs; ++i) z += c[1 + i] * x[i];
        weights[o] += w;
        sums[o] += w * z;
      }
    }

    return detail::defuzzify(weights, sums, outputs_, num_outputs_, outputs);
  }

  // ---- inspection (for exporters, code generators and tests) -------------------------------

  constexpr Status build_status() const noexcept { return build_.status; }
  constexpr bool valid() const noexcept { return build_.valid; }
  constexpr std::size_t num_inputs() const noexcept { return premises_.num_inputs; }
  constexpr std::size_t num_outputs() const noexcept { return num_outputs_; }
  constexpr std::size_t num_terms() const noexcept { return premises_.num_terms; }
  constexpr std::size_t num_rules() const noexcept { return num_rules_; }
  constexpr const InputOptions<T>& input(Index i) const noexcept { return premises_.inputs[i]; }
  constexpr const OutputOptions<T>& output(Index o) const noexcept { return outputs_[o]; }
  constexpr const Term<T>& term(Index t) const noexcept { return premises_.terms[t]; }
  constexpr Index term_input(Index t) const noexcept { return premises_.term_input[t]; }
  constexpr const RuleType& rule(Index r) const noexcept { return rules_[r]; }
  constexpr Conjunction conjunction() const noexcept { return conjunction_; }
  constexpr T firing_threshold() const noexcept { return firing_threshold_; }

 private:
  constexpr Status validate_rule(const RuleType& r) const noexcept {
    if (!(r.weight >= T(0) && r.weight <= T(1))) return Status::InvalidParameter;
    if (r.num_conditions == 0) return Status::EmptyRuleBase;
    bool any = false;
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      if (!r.concludes[o]) continue;
      any = true;
      for (std::size_t i = 0; i <= premises_.num_inputs; ++i) {
        if (!detail::finite(r.coefficients[o][i])) return Status::InvalidParameter;
      }
    }
    return any ? Status::Ok : Status::EmptyRuleBase;
  }

  detail::Premises<T, MaxInputs, MaxTerms> premises_;
  OutputOptions<T> outputs_[MaxOutputs] = {};
  RuleType rules_[MaxRules] = {};
  std::size_t num_outputs_ = 0, num_rules_ = 0;
  Conjunction conjunction_ = Conjunction::Minimum;
  T firing_threshold_ = 0;
  detail::BuildState build_;
};

}  // namespace tsk

#endif  // TSK_ENGINE_HPP
