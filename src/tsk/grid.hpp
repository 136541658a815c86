// tsk/grid.hpp — the fast path for two ordered partitions: one rule per pair of terms.
//
// A two-input TSK whose rules are "IF x_0 is A_i AND x_1 is B_k THEN y_o = c_o0 + c_o1 x_1 + …"
// over two ordered partitions (further inputs may appear in the consequents) fires at most the
// four rules around (x_0, x_1): on each premise input only the two terms whose cores bracket the
// value can have a positive degree. GridEngine is compiled from a validated general Engine of
// that shape and evaluates only those four rules, with the Engine's own arithmetic in the
// Engine's order (the same membership function, conjunction, threshold, consequent sum and
// defuzzification, the rules taken in their rule order), so its outputs and statuses are the
// Engine's, bit for bit.
//
// Terms must be triangles or trapezoids (open shoulders included) whose supports reach no
// further than the neighbours' cores; each pair of terms has at most one rule, every rule has
// exactly one non-negated condition on each premise input.
#ifndef TSK_GRID_HPP
#define TSK_GRID_HPP

#include <cstddef>

#include "tsk/engine.hpp"

namespace tsk {

template <typename T, std::size_t MaxInputs, std::size_t MaxOutputs, std::size_t MaxTerms0,
          std::size_t MaxTerms1>
class GridEngine {
  static_assert(MaxInputs >= 2 && MaxOutputs > 0, "two premise inputs and an output");
  static_assert(MaxTerms0 >= 2 && MaxTerms1 >= 2, "a partition needs two terms");

 public:
  using value_type = T;
  static constexpr std::size_t max_inputs = MaxInputs;
  static constexpr std::size_t max_outputs = MaxOutputs;

  /// Takes the rules of a validated Engine; InvalidParameter when they are not a grid over two
  /// ordered partitions, CapacityExceeded when they do not fit, NotValidated for an engine
  /// that is not valid. Anything but Ok leaves this engine invalid.
  template <std::size_t N, std::size_t R>
  constexpr Status compile(const Engine<T, MaxInputs, MaxOutputs, N, R>& g) noexcept {
    *this = GridEngine{};
    if (!g.valid()) return Status::NotValidated;
    if (g.num_inputs() < 2) return Status::InvalidParameter;
    num_inputs_ = g.num_inputs();
    num_outputs_ = g.num_outputs();
    for (std::size_t i = 0; i < num_inputs_; ++i) inputs_[i] = g.input(static_cast<Index>(i));
    for (std::size_t o = 0; o < num_outputs_; ++o) outputs_[o] = g.output(static_cast<Index>(o));
    conjunction_ = g.conjunction();
    threshold_ = g.firing_threshold();
    Index position[N] = {};  // a term's place in its partition
    for (std::size_t t = 0; t < g.num_terms(); ++t) {
      const Index input = g.term_input(static_cast<Index>(t));
      if (input > 1) return Status::InvalidParameter;
      Axis& a = axes_[input];
      if (a.count >= (input == 0 ? MaxTerms0 : MaxTerms1)) return Status::CapacityExceeded;
      position[t] = static_cast<Index>(a.count);
      a.terms[a.count++] = g.term(static_cast<Index>(t));
    }
    for (const Axis& a : axes_) {
      if (a.count < 2 || !ordered(a)) return Status::InvalidParameter;
    }
    for (std::size_t r = 0; r < g.num_rules(); ++r) {
      const auto& rule = g.rule(static_cast<Index>(r));
      if (rule.num_conditions != 2) return Status::InvalidParameter;
      Index at[2] = {kNoIndex, kNoIndex};
      for (std::size_t c = 0; c < 2; ++c) {
        const Condition& cond = rule.conditions[c];
        const Index input = g.term_input(cond.term);
        if (cond.negated || at[input] != kNoIndex) return Status::InvalidParameter;
        at[input] = position[cond.term];
      }
      Cell& cell = cells_[at[0]][at[1]];
      if (cell.rule != kNoIndex) return Status::InvalidParameter;  // one rule per pair
      cell.rule = static_cast<Index>(r);
      cell.weight = rule.weight;
      for (std::size_t o = 0; o < num_outputs_; ++o) {
        cell.concludes[o] = rule.concludes[o];
        for (std::size_t i = 0; i <= MaxInputs; ++i)
          cell.coefficients[o][i] = rule.coefficients[o][i];
      }
    }
    valid_ = true;
    return Status::Ok;
  }

  /// As Engine::evaluate: `inputs` holds num_inputs() values, `outputs` receives num_outputs().
  constexpr Status evaluate(const T* inputs, T* outputs) const noexcept {
    if (!valid_) return detail::fall_back(outputs, outputs_, num_outputs_, Status::NotValidated);
    T x[MaxInputs] = {};
    for (std::size_t i = 0; i < num_inputs_; ++i) {
      if (!detail::finite(inputs[i])) {
        return detail::fall_back(outputs, outputs_, num_outputs_, Status::NonFiniteInput);
      }
      const InputOptions<T>& in = inputs_[i];
      x[i] = in.clamp ? detail::clamp(inputs[i], in.min, in.max) : inputs[i];
    }
    // The two candidate terms on each input and their degrees.
    std::size_t lo[2] = {};
    T mu[2][2] = {};
    for (std::size_t a = 0; a < 2; ++a) {
      lo[a] = bracket(axes_[a], x[a]);
      mu[a][0] = membership(axes_[a].terms[lo[a]], x[a]);
      mu[a][1] = membership(axes_[a].terms[lo[a] + 1], x[a]);
    }
    // The four candidate rules, in rule order (the Engine's summation order).
    const Cell* fired[4] = {};
    T degree[4] = {};
    std::size_t n = 0;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        const Cell& c = cells_[lo[0] + i][lo[1] + k];
        if (c.rule == kNoIndex) continue;
        std::size_t j = n++;
        for (; j > 0 && fired[j - 1]->rule > c.rule; --j) {
          fired[j] = fired[j - 1];
          degree[j] = degree[j - 1];
        }
        fired[j] = &c;
        degree[j] = conjoin(mu[0][i], mu[1][k]);
      }
    }
    T weights[MaxOutputs] = {};
    T sums[MaxOutputs] = {};
    for (std::size_t r = 0; r < n; ++r) {
      const Cell& c = *fired[r];
      const T w = c.weight * degree[r];
      if (!detail::fires(w, threshold_)) continue;
      for (std::size_t o = 0; o < num_outputs_; ++o) {
        if (!c.concludes[o]) continue;
        const T* k = c.coefficients[o];
        T z = k[0];
        for (std::size_t i = 0; i < num_inputs_; ++i) z += k[1 + i] * x[i];
        weights[o] += w;
        sums[o] += w * z;
      }
    }
    return detail::defuzzify(weights, sums, outputs_, num_outputs_, outputs);
  }

  constexpr bool valid() const noexcept { return valid_; }
  constexpr std::size_t num_inputs() const noexcept { return num_inputs_; }
  constexpr std::size_t num_outputs() const noexcept { return num_outputs_; }
  constexpr const OutputOptions<T>& output(Index o) const noexcept { return outputs_[o]; }

 private:
  static constexpr std::size_t kMaxTerms = MaxTerms0 > MaxTerms1 ? MaxTerms0 : MaxTerms1;
  struct Axis {
    std::size_t count = 0;
    Term<T> terms[kMaxTerms] = {};
  };
  struct Cell {
    Index rule = kNoIndex;
    T weight = 0;
    bool concludes[MaxOutputs] = {};
    T coefficients[MaxOutputs][MaxInputs + 1] = {};
  };

  // A term's core (where its degree is its height) and support, for triangles and trapezoids.
  static constexpr T core_lo(const Term<T>& t) noexcept { return t.b; }
  static constexpr T core_hi(const Term<T>& t) noexcept {
    return t.shape == Shape::Triangle ? t.b : t.c;
  }
  static constexpr T support_hi(const Term<T>& t) noexcept {
    return t.shape == Shape::Triangle ? t.c : t.d;
  }

  // Only neighbours overlap: each support ends at or before the next core and starts at or
  // after the previous one, so at x only the two terms around it can have a positive degree.
  static constexpr bool ordered(const Axis& a) noexcept {
    for (std::size_t k = 0; k < a.count; ++k) {
      const Term<T>& t = a.terms[k];
      if (t.shape != Shape::Triangle && t.shape != Shape::Trapezoid) return false;
      if (k + 1 < a.count) {
        const Term<T>& next = a.terms[k + 1];
        if (!(core_hi(t) <= core_lo(next) && support_hi(t) <= core_lo(next) &&
              next.a >= core_hi(t))) {
          return false;
        }
      }
    }
    return true;
  }

  // The first of the two terms around x: the last whose core starts at or left of x, at most
  // the second last (0 left of every core).
  static constexpr std::size_t bracket(const Axis& a, T x) noexcept {
    std::size_t lo = 0, hi = a.count - 1;  // invariant: the answer is in [lo, hi)
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (core_lo(a.terms[mid]) <= x) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return lo;
  }

  // detail::antecedent's arithmetic for two conditions: 1·m0·m1, or the smaller.
  constexpr T conjoin(T m0, T m1) const noexcept {
    if (conjunction_ == Conjunction::Product) return T(1) * m0 * m1;
    T d = T(1);
    if (m0 < d) d = m0;
    if (m1 < d) d = m1;
    return d;
  }

  InputOptions<T> inputs_[MaxInputs] = {};
  OutputOptions<T> outputs_[MaxOutputs] = {};
  std::size_t num_inputs_ = 0, num_outputs_ = 0;
  Axis axes_[2] = {};
  Cell cells_[MaxTerms0][MaxTerms1] = {};
  Conjunction conjunction_ = Conjunction::Minimum;
  T threshold_ = 0;
  bool valid_ = false;
};

}  // namespace tsk

#endif  // TSK_GRID_HPP
