// tsk/mamdani.hpp — a Mamdani engine on the library's terms: fuzzy consequents, centroid output.
//
// Inputs x_1..x_N with terms, outputs y_1..y_M, each with terms over a finite range [min, max],
// rules r = 1..R of the form
//   IF x_i is [not] A AND x_j is [not] B ... THEN y_o is C AND y_p is D ...  (WITH w_r)
// A rule's degree is w_r times the conjunction (minimum or product) of its conditions, "is not
// A" having degree 1 - mu_A(x); rules fire when the degree is > 0 and >= the firing threshold,
// exactly as in tsk::Engine. Each fired rule shapes its conclusion's term by the implication,
// min(mu_C(y), degree) (clipping) or degree * mu_C(y) (scaling), and each output aggregates
// those shaped sets, in rule order, by the maximum, the sum a + b, or the probabilistic sum
// a + b - a b. The output is the centroid of the aggregated set, integrated like fuzzylite 6.0's
// Centroid: the midpoint rule with `resolution` samples (100 by default)
//   y_k = min + (k + 1/2) dx,  dx = (max - min) / resolution,  y = sum mu(y_k) y_k / sum mu(y_k).
//
// Capacities are template parameters; storage is inline (no heap); every call is noexcept.
// Build with add_*/set_*, then validate(); evaluate() before a successful validate() returns
// Status::NotValidated. Builder calls that fail return kNoIndex or a Status and record the first
// error, which validate() reports.
//
// Fallbacks: a NaN or infinite input gives every output its fallback (NonFiniteInput). An
// output on which no rule fired, or whose aggregated set is 0 at every sample (the centroid
// would be 0/0), takes its fallback and the call reports NoRuleFired. Outputs are always finite.
#ifndef TSK_MAMDANI_HPP
#define TSK_MAMDANI_HPP

#include <cstddef>
#include <cstdint>

#include "tsk/membership.hpp"
#include "tsk/options.hpp"
#include "tsk/premises.hpp"
#include "tsk/status.hpp"

namespace tsk {

/// How a fired rule's degree shapes its conclusion's term.
enum class Implication : std::uint8_t {
  Minimum,  ///< min(mu(y), degree): clipping (fuzzylite Minimum)
  Product,  ///< degree * mu(y): scaling (fuzzylite AlgebraicProduct)
};

/// How an output combines the shaped sets of its fired rules.
enum class Aggregation : std::uint8_t {
  Maximum,           ///< max(a, b) (fuzzylite Maximum)
  Sum,               ///< a + b, unbounded (fuzzylite UnboundedSum)
  ProbabilisticSum,  ///< a + b - a b (fuzzylite AlgebraicSum)
};

/// fuzzylite's default resolution of its integral defuzzifiers.
constexpr int kDefaultResolution = 100;

template <typename T>
struct MamdaniOutputOptions {
  T min = 0;  ///< range integrated over by the centroid; finite, min < max
  T max = 0;
  T fallback = 0;  ///< value when no rule fires or the input is unusable; finite
  Aggregation aggregation = Aggregation::Maximum;
  int resolution = kDefaultResolution;  ///< samples of the range, >= 1
};

template <std::size_t MaxInputs, std::size_t MaxOutputs, typename T>
struct MamdaniRule {
  T weight = 1;
  std::uint8_t num_conditions = 0;
  Condition conditions[MaxInputs] = {};
  Index conclusions[MaxOutputs] = {};  ///< output term per output, kNoIndex for none
};

template <typename T, std::size_t MaxInputs, std::size_t MaxOutputs, std::size_t MaxInputTerms,
          std::size_t MaxOutputTerms, std::size_t MaxRules>
class MamdaniEngine : public detail::RuleEngineCapacities<T, MaxInputs, MaxOutputs, MaxRules> {
  static_assert(MaxInputTerms > 0 && MaxOutputTerms > 0 && MaxInputTerms < kNoIndex &&
                    MaxOutputTerms < kNoIndex,
                "term capacities must be positive and fit Index");

 public:
  using RuleType = MamdaniRule<MaxInputs, MaxOutputs, T>;
  static constexpr std::size_t max_input_terms = MaxInputTerms;
  static constexpr std::size_t max_output_terms = MaxOutputTerms;

  // ---- building ---------------------------------------------------------------------------

  Index add_input(const InputOptions<T>& options = {}) noexcept {
    return premises_.add_input(build_, options);
  }

  /// Adds a term on `input`; its index names it in rule conditions.
  Index add_input_term(Index input, const Term<T>& term) noexcept {
    return premises_.add_term(build_, input, term);
  }

  Index add_output(const MamdaniOutputOptions<T>& options) noexcept {
    if (num_outputs_ >= MaxOutputs) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    outputs_[num_outputs_] = options;
    return static_cast<Index>(num_outputs_++);
  }

  /// Adds a term on `output`; its index names it in rule conclusions.
  Index add_output_term(Index output, const Term<T>& term) noexcept {
    if (output >= num_outputs_) return build_.fail_index(Status::IndexOutOfRange);
    if (num_output_terms_ >= MaxOutputTerms) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    output_terms_[num_output_terms_] = term;
    output_term_owner_[num_output_terms_] = output;
    return static_cast<Index>(num_output_terms_++);
  }

  /// Adds an empty rule with weight w in [0, 1]; give it conditions and conclusions next.
  Index add_rule(T weight = 1) noexcept {
    if (num_rules_ >= MaxRules) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    RuleType& r = rules_[num_rules_];
    r.weight = weight;
    for (Index& c : r.conclusions) c = kNoIndex;
    return static_cast<Index>(num_rules_++);
  }

  /// Adds "input is [not] term" to the rule's conjunction (`term` is an input term).
  Status add_condition(Index rule, Index term, bool negated = false) noexcept {
    // (The capacity bound is implied by the count; it lets the compiler see it too.)
    if (rule >= num_rules_ || rule >= MaxRules || term >= premises_.num_terms) {
      return build_.fail(Status::IndexOutOfRange);
    }
    return detail::add_condition<MaxInputs>(build_, rules_[rule], term, negated);
  }

  /// Adds "output is term" to the rule's conclusions (`term` is an output term); one
  /// conclusion per output and rule (a second one is InvalidParameter).
  Status add_conclusion(Index rule, Index term) noexcept {
    if (rule >= num_rules_ || rule >= MaxRules || term >= num_output_terms_) {
      return build_.fail(Status::IndexOutOfRange);
    }
    Index& c = rules_[rule].conclusions[output_term_owner_[term]];
    if (c != kNoIndex) return build_.fail(Status::InvalidParameter);
    build_.changed();
    c = term;
    return Status::Ok;
  }

  void set_conjunction(Conjunction c) noexcept { build_.set(conjunction_, c); }

  void set_implication(Implication i) noexcept { build_.set(implication_, i); }

  /// Rules whose degree is below this do not fire (0 by default; fuzzylite uses 1e-6).
  void set_firing_threshold(T threshold) noexcept { build_.set(firing_threshold_, threshold); }

  /// Checks the whole definition; evaluation is possible only after it returned Ok.
  Status validate() noexcept {
    if (const Status s = build_.begin_validation(); s != Status::Ok) return s;
    if (const Status s =
            premises_.validate_rule_base(num_outputs_, num_rules_, firing_threshold_, conjunction_);
        s != Status::Ok) {
      return s;
    }
    if (implication_ != Implication::Minimum && implication_ != Implication::Product) {
      return Status::InvalidParameter;
    }
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      const Status s = validate_output(static_cast<Index>(o));
      if (s != Status::Ok) return s;
    }
    for (std::size_t t = 0; t < num_output_terms_; ++t) {
      const Status s = validate_term(output_terms_[t]);
      if (s != Status::Ok) return s;
    }
    for (std::size_t r = 0; r < num_rules_; ++r) {
      const RuleType& rule = rules_[r];
      if (!(rule.weight >= T(0) && rule.weight <= T(1))) return Status::InvalidParameter;
      if (rule.num_conditions == 0) return Status::EmptyRuleBase;
      bool any = false;
      for (std::size_t o = 0; o < num_outputs_; ++o) any = any || rule.conclusions[o] != kNoIndex;
      if (!any) return Status::EmptyRuleBase;
    }
    build_.valid = true;
    return Status::Ok;
  }

  // ---- evaluation -------------------------------------------------------------------------

  /// Evaluates the engine: `inputs` holds num_inputs() values, `outputs` receives num_outputs().
  Status evaluate(const T* inputs, T* outputs) const noexcept {
    if (!build_.valid) return fall_back(outputs, Status::NotValidated);
    T x[MaxInputs] = {};
    T mu[MaxInputTerms] = {};
    if (!premises_.fuzzify(inputs, x, mu)) return fall_back(outputs, Status::NonFiniteInput);
    // Degrees of the fired rules (0 for the others), kept for the non-max aggregations.
    T degree[MaxRules] = {};
    bool fired[MaxOutputs] = {};
    // Max aggregation folds the rules concluding on one term into their largest degree:
    // max_r min(mu, w_r) = min(mu, max_r w_r) and max_r w_r mu = (max_r w_r) mu, both exact.
    T level[MaxOutputTerms] = {};
    for (std::size_t r = 0; r < num_rules_; ++r) {
      const RuleType& rule = rules_[r];
      const T w = rule.weight * detail::antecedent(rule, mu, conjunction_);
      if (!detail::fires(w, firing_threshold_)) continue;
      degree[r] = w;
      for (std::size_t o = 0; o < num_outputs_; ++o) {
        const Index c = rule.conclusions[o];
        if (c == kNoIndex) continue;
        fired[o] = true;
        if (w > level[c]) level[c] = w;
      }
    }

    Status status = Status::Ok;
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      const MamdaniOutputOptions<T>& out = outputs_[o];
      T y = T(0);
      if (!fired[o] || !centroid(static_cast<Index>(o), level, degree, y)) {
        outputs[o] = out.fallback;
        status = Status::NoRuleFired;
        continue;
      }
      outputs[o] = y;
    }
    return status;
  }

  // ---- inspection (for exporters, cross-checks and tests) ---------------------------------

  Status build_status() const noexcept { return build_.status; }
  bool valid() const noexcept { return build_.valid; }
  std::size_t num_inputs() const noexcept { return premises_.num_inputs; }
  std::size_t num_outputs() const noexcept { return num_outputs_; }
  std::size_t num_input_terms() const noexcept { return premises_.num_terms; }
  std::size_t num_output_terms() const noexcept { return num_output_terms_; }
  std::size_t num_rules() const noexcept { return num_rules_; }
  const InputOptions<T>& input(Index i) const noexcept { return premises_.inputs[i]; }
  const MamdaniOutputOptions<T>& output(Index o) const noexcept { return outputs_[o]; }
  const Term<T>& input_term(Index t) const noexcept { return premises_.terms[t]; }
  Index input_term_owner(Index t) const noexcept { return premises_.term_input[t]; }
  const Term<T>& output_term(Index t) const noexcept { return output_terms_[t]; }
  Index output_term_owner(Index t) const noexcept { return output_term_owner_[t]; }
  const RuleType& rule(Index r) const noexcept { return rules_[r]; }
  Conjunction conjunction() const noexcept { return conjunction_; }
  Implication implication() const noexcept { return implication_; }
  T firing_threshold() const noexcept { return firing_threshold_; }

 private:
  T implied(Index term, T degree, T y) const noexcept {
    const T m = membership(output_terms_[term], y);
    if (implication_ == Implication::Product) return m * degree;
    return m < degree ? m : degree;
  }

  static T aggregate(Aggregation a, T acc, T v) noexcept {
    switch (a) {
      case Aggregation::Maximum: return v > acc ? v : acc;
      case Aggregation::Sum: return acc + v;
      case Aggregation::ProbabilisticSum: return acc + v - acc * v;
    }
    return acc;
  }

  // The aggregated set of output o at y: max over the folded levels, or the rules in order.
  T aggregated(Index o, const T* level, const T* degree, T y) const noexcept {
    const Aggregation a = outputs_[o].aggregation;
    T acc = T(0);
    if (a == Aggregation::Maximum) {
      for (std::size_t t = 0; t < num_output_terms_; ++t) {
        if (level[t] > T(0) && output_term_owner_[t] == o) {
          acc = aggregate(a, acc, implied(static_cast<Index>(t), level[t], y));
        }
      }
      return acc;
    }
    for (std::size_t r = 0; r < num_rules_; ++r) {
      const Index c = rules_[r].conclusions[o];
      if (degree[r] > T(0) && c != kNoIndex) acc = aggregate(a, acc, implied(c, degree[r], y));
    }
    return acc;
  }

  // fuzzylite's Centroid: midpoint rule, the same sums in the same order. False when the area
  // (or the result) is not a positive, finite number.
  bool centroid(Index o, const T* level, const T* degree, T& y) const noexcept {
    const MamdaniOutputOptions<T>& out = outputs_[o];
    const T dx = (out.max - out.min) / T(out.resolution);
    T area = T(0), moment = T(0);
    for (int k = 0; k < out.resolution; ++k) {
      const T yk = out.min + (T(k) + T(0.5)) * dx;
      const T m = aggregated(o, level, degree, yk);
      moment += m * yk;
      area += m;
    }
    if (!(area > T(0))) return false;
    y = moment / area;
    return detail::finite(y);
  }

  Status validate_output(Index o) const noexcept {
    const MamdaniOutputOptions<T>& out = outputs_[o];
    if (!detail::finite(out.fallback)) return Status::InvalidParameter;
    if (!detail::finite(out.min) || !detail::finite(out.max)) return Status::InvalidParameter;
    if (!(out.min < out.max)) return Status::UnsortedParameters;
    if (!detail::finite(out.max - out.min)) return Status::InvalidParameter;
    if (out.resolution < 1) return Status::InvalidParameter;
    if (out.aggregation != Aggregation::Maximum && out.aggregation != Aggregation::Sum &&
        out.aggregation != Aggregation::ProbabilisticSum) {
      return Status::InvalidParameter;
    }
    for (std::size_t t = 0; t < num_output_terms_; ++t) {
      if (output_term_owner_[t] == o) return Status::Ok;
    }
    return Status::EmptyDefinition;  // an output without terms can never conclude
  }

  Status fall_back(T* outputs, Status why) const noexcept {
    for (std::size_t o = 0; o < num_outputs_; ++o) outputs[o] = outputs_[o].fallback;
    return why;
  }

  detail::Premises<T, MaxInputs, MaxInputTerms> premises_;
  MamdaniOutputOptions<T> outputs_[MaxOutputs] = {};
  Term<T> output_terms_[MaxOutputTerms] = {};
  Index output_term_owner_[MaxOutputTerms] = {};
  RuleType rules_[MaxRules] = {};
  std::size_t num_outputs_ = 0, num_output_terms_ = 0;
  std::size_t num_rules_ = 0;
  Conjunction conjunction_ = Conjunction::Minimum;
  Implication implication_ = Implication::Minimum;
  T firing_threshold_ = 0;
  detail::BuildState build_;
};

}  // namespace tsk

#endif  // TSK_MAMDANI_HPP
