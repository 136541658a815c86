// tsk/partition.hpp — the fast path: one input, an ordered partition, one rule per term.
//
// The paper's controller has this shape: one input e covered left to right by piecewise-linear
// terms, rule i reads "IF e is A_i THEN y_o = a_io e + b_io" for every output o, and each output
// is the weighted average (or sum) of the fired rules. At any e only the few terms whose support
// contains e can fire, so evaluation finds the first of them by binary search over the supports'
// right edges and stops at the first term that starts right of e: for a partition where
// neighbours overlap, that is two terms, two linear functions per output and one division.
//
// Terms must be piecewise linear (Triangle, Trapezoid with or without open shoulders,
// Rectangle) and ordered: their supports' left edges and right edges must both be
// non-decreasing. The results equal the general Engine's for the same rules (up to rounding:
// slopes are precomputed as reciprocals, so no division happens per term).
//
// Fallbacks and statuses are the general Engine's (see tsk/engine.hpp).
#ifndef TSK_PARTITION_HPP
#define TSK_PARTITION_HPP

#include <cstddef>
#include <limits>
#include <utility>

#include "tsk/membership.hpp"
#include "tsk/options.hpp"
#include "tsk/status.hpp"

namespace tsk {

template <typename T, std::size_t MaxTerms, std::size_t MaxOutputs>
class PartitionEngine {
  static_assert(MaxTerms > 0 && MaxOutputs > 0, "capacities must be positive");
  static_assert(MaxTerms < kNoIndex && MaxOutputs < kNoIndex, "capacities must fit Index");

 public:
  using value_type = T;
  static constexpr std::size_t max_terms = MaxTerms;
  static constexpr std::size_t max_outputs = MaxOutputs;

  // ---- building ---------------------------------------------------------------------------

  constexpr void set_input(const InputOptions<T>& options) noexcept { build_.set(input_, options); }

  constexpr Index add_output(const OutputOptions<T>& options = {}) noexcept {
    if (num_outputs_ >= MaxOutputs) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    outputs_[num_outputs_] = options;
    return static_cast<Index>(num_outputs_++);
  }

  /// Adds term i and with it rule i, of weight w in [0, 1]; its consequents start at 0.
  /// Terms must be added left to right.
  constexpr Index add_term(const Term<T>& term, T weight = 1) noexcept {
    if (num_terms_ >= MaxTerms) return build_.fail_index(Status::CapacityExceeded);
    build_.changed();
    terms_[num_terms_] = term;
    weights_[num_terms_] = weight;
    return static_cast<Index>(num_terms_++);
  }

  /// Rule `term`'s consequent for `output`: y = slope * x + offset.
  constexpr Status set_linear(Index term, Index output, T slope, T offset) noexcept {
    if (term >= num_terms_ || output >= num_outputs_) return build_.fail(Status::IndexOutOfRange);
    build_.changed();
    rows_[term].slope[output] = slope;
    rows_[term].offset[output] = offset;
    return Status::Ok;
  }

  constexpr Status set_constant(Index term, Index output, T value) noexcept {
    return set_linear(term, output, T(0), value);
  }

  /// Rules whose degree is below this do not fire (0 by default; fuzzylite uses 1e-6).
  constexpr void set_firing_threshold(T threshold) noexcept {
    build_.set(firing_threshold_, threshold);
  }

  /// Checks the definition and precomputes the evaluation tables.
  constexpr Status validate() noexcept {
    if (const Status s = build_.begin_validation(); s != Status::Ok) return s;
    if (num_terms_ == 0 || num_outputs_ == 0) return Status::EmptyDefinition;
    if (!(firing_threshold_ >= T(0) && firing_threshold_ <= T(1))) return Status::InvalidParameter;
    Status s = detail::validate_range(input_.min, input_.max);
    if (s != Status::Ok) return s;
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      s = detail::validate_output(outputs_[o]);
      if (s != Status::Ok) return s;
    }
    for (std::size_t t = 0; t < num_terms_; ++t) {
      s = validate_term(terms_[t]);
      if (s != Status::Ok) return s;
      if (!piecewise_linear(terms_[t].shape)) return Status::UnsupportedTerm;
      if (!(weights_[t] >= T(0) && weights_[t] <= T(1))) return Status::InvalidParameter;
      for (std::size_t o = 0; o < num_outputs_; ++o) {
        if (!detail::finite(rows_[t].slope[o]) || !detail::finite(rows_[t].offset[o])) {
          return Status::InvalidParameter;
        }
      }
      const Support<T> sup = support(terms_[t]);
      if (t > 0 && (sup.lo < rows_[t - 1].lo || sup.hi < hi_[t - 1])) return Status::NotAPartition;
      rows_[t].lo = sup.lo;
      hi_[t] = sup.hi;
      set_piece(rows_[t], terms_[t], weights_[t]);
    }
    for (std::size_t t = num_terms_; t < MaxTerms; ++t) hi_[t] = infinity<T>();  // search pads
    // "degree > 0 and degree >= threshold" as one comparison (degrees below the smallest normal
    // number are negligible, and flush-to-zero FPUs would not see them anyway).
    fire_at_ = firing_threshold_ > T(0) ? firing_threshold_ : std::numeric_limits<T>::min();
    build_.valid = true;
    return Status::Ok;
  }

  // ---- evaluation -------------------------------------------------------------------------

  /// Evaluates all outputs at x; `outputs` receives num_outputs() values.
  constexpr Status evaluate(T x, T* outputs) const noexcept {
    if (!build_.valid)
      return detail::fall_back(outputs, outputs_, num_outputs_, Status::NotValidated);
    if (!detail::finite(x))
      return detail::fall_back(outputs, outputs_, num_outputs_, Status::NonFiniteInput);
    if (input_.clamp) x = detail::clamp(x, input_.min, input_.max);

    // The loop of fired_rules(), written out: through a lambda, Cortex-M0 spills the q16_16
    // sums (tests/cross measures it).
    T total = 0;
    Sums acc = zero_sums(std::make_index_sequence<MaxOutputs>{});
    for (std::size_t i = first_candidate(x); i < num_terms_ && rows_[i].lo <= x; ++i) {
      const Row& p = rows_[i];
      const T mu = degree(p, x);
      if (!(mu >= fire_at_)) continue;
      total += mu;
      for (std::size_t o = 0; o < MaxOutputs; ++o) acc.v[o] += mu * (p.slope[o] * x + p.offset[o]);
    }
    if (!(total > T(0)))
      return detail::fall_back(outputs, outputs_, num_outputs_, Status::NoRuleFired);

    const auto inv = ScalarTraits<T>::reciprocal(total);
    Status status = Status::Ok;
    for (std::size_t o = 0; o < num_outputs_; ++o) {
      const OutputOptions<T>& out = outputs_[o];
      const T y = out.defuzzifier == Defuzzifier::WeightedAverage
                      ? ScalarTraits<T>::quotient(acc.v[o], total, inv)
                      : acc.v[o];
      if (!detail::finite(y)) {
        outputs[o] = out.fallback;
        status = Status::NonFiniteOutput;
      } else {
        outputs[o] = out.clamp ? detail::clamp(y, out.min, out.max) : y;
      }
    }
    return status;
  }

  /// The rules that fire at x, as evaluate() weighs them: calls fired(rule, degree) for each,
  /// left to right (with neighbours overlapping, at most two), and returns their total degree.
  /// Calls nothing and returns 0 when the engine is not valid or x is not finite.
  template <typename F>
  constexpr T for_each_fired(T x, F&& fired) const noexcept {
    if (!build_.valid || !detail::finite(x)) return T(0);
    if (input_.clamp) x = detail::clamp(x, input_.min, input_.max);
    return fired_rules(x, [&](std::size_t i, T mu) { fired(static_cast<Index>(i), mu); });
  }

  // ---- inspection -------------------------------------------------------------------------

  constexpr Status build_status() const noexcept { return build_.status; }
  constexpr bool valid() const noexcept { return build_.valid; }
  constexpr std::size_t num_terms() const noexcept { return num_terms_; }
  constexpr std::size_t num_outputs() const noexcept { return num_outputs_; }
  constexpr const InputOptions<T>& input() const noexcept { return input_; }
  constexpr const OutputOptions<T>& output(Index o) const noexcept { return outputs_[o]; }
  constexpr const Term<T>& term(Index t) const noexcept { return terms_[t]; }
  constexpr T weight(Index t) const noexcept { return weights_[t]; }
  constexpr T slope(Index t, Index o) const noexcept { return rows_[t].slope[o]; }
  constexpr T offset(Index t, Index o) const noexcept { return rows_[t].offset[o]; }
  constexpr T firing_threshold() const noexcept { return firing_threshold_; }

 private:
  // Everything evaluation reads about term i, in one record: the support's left edge; the term
  // as trapezoid scaled by s = height * weight, i.e. s + (x - b) rise left of b, s + (c - x) fall
  // right of c and s between, inside its support (b = -inf, c = +inf for a flat side); and rule
  // i's consequents.
  struct Row {
    T lo, b, c, rise, fall, scale;
    T slope[MaxOutputs];
    T offset[MaxOutputs];
  };

  // The outputs' sums. Started from one zero per element, not "= {}": clearing the array as a
  // whole, GCC calls memset for these few bytes on small cores.
  struct Sums {
    T v[MaxOutputs];
  };
  template <std::size_t... I>
  static constexpr Sums zero_sums(std::index_sequence<I...>) noexcept {
    return {{(static_cast<void>(I), T(0))...}};
  }

  static constexpr bool piecewise_linear(Shape s) noexcept {
    return s == Shape::Triangle || s == Shape::Trapezoid || s == Shape::Rectangle;
  }

  static constexpr void set_piece(Row& row, const Term<T>& t, T weight) noexcept {
    const T inf = infinity<T>();
    T a = t.a, b = t.b, c = t.c, d = t.d;
    if (t.shape == Shape::Triangle) {
      d = t.c;
      c = t.b;
    } else if (t.shape == Shape::Rectangle) {
      d = c = t.b;
      b = t.a;
    }
    row.scale = t.height * weight;
    // Open sides (a = -inf or d = +inf) and vertical edges (a = b or c = d) impose nothing
    // inside the support: the plateau then extends to infinity on that side.
    const bool rises = a != -inf && a < b;
    const bool falls = d != inf && c < d;
    row.b = rises ? b : -inf;
    row.c = falls ? c : inf;
    row.rise = rises ? row.scale / (b - a) : T(0);
    row.fall = falls ? row.scale / (d - c) : T(0);
  }

  // Visits the terms whose support holds x (clamped, finite) with their degree, skipping those
  // below the firing threshold; returns the total degree.
  template <typename F>
  constexpr T fired_rules(T x, F&& visit) const noexcept {
    T total = 0;
    for (std::size_t i = first_candidate(x); i < num_terms_ && rows_[i].lo <= x; ++i) {
      const T mu = degree(rows_[i], x);
      if (!(mu >= fire_at_)) continue;
      total += mu;
      visit(i, mu);
    }
    return total;
  }

  // Term p's degree at x inside its support: a trapezoid is its rising line left of b, its
  // falling line right of c, and its plateau between (one line computed).
  static constexpr T degree(const Row& p, T x) noexcept {
    if (x < p.b) return p.scale + (x - p.b) * p.rise;
    if (p.c < x) return p.scale + (p.c - x) * p.fall;
    return p.scale;
  }

  // Index of the first term whose support's right edge is >= x: a branch-free lower bound over
  // the whole capacity (unused slots hold +inf), unrolled at compile time into
  // ceil(log2(MaxTerms)) compare-and-select steps.
  template <std::size_t N>
  static constexpr const T* lower_bound_step(const T* base, T x) noexcept {
    if constexpr (N <= 1) {
      return base;
    } else {
      constexpr std::size_t half = N / 2;
      return lower_bound_step<N - half>(base[half - 1] < x ? base + half : base, x);
    }
  }
  constexpr std::size_t first_candidate(T x) const noexcept {
    const T* base = lower_bound_step<MaxTerms>(hi_, x);
    return static_cast<std::size_t>(base - hi_) + (*base < x ? 1 : 0);
  }

  InputOptions<T> input_ = {};
  OutputOptions<T> outputs_[MaxOutputs] = {};
  Term<T> terms_[MaxTerms] = {};
  T weights_[MaxTerms] = {};
  Row rows_[MaxTerms] = {};  // consequents from the builders, the rest filled by validate()
  T hi_[MaxTerms] = {};      // support right edges, for the search; filled by validate()
  T fire_at_ = 0;
  std::size_t num_terms_ = 0, num_outputs_ = 0;
  T firing_threshold_ = 0;
  detail::BuildState build_;
};

}  // namespace tsk

#endif  // TSK_PARTITION_HPP
