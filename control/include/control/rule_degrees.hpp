// control/rule_degrees.hpp — each rule's firing degree at the TSK law's inputs, as the engine
// weighs it: the premise's degree at the (clamped) inputs times the rule's weight, 0 below the
// firing threshold; all 0 when an input is not finite. One overload per engine layout, so the
// firmware's rule-degrees frame and the adaptive law's regressor read the engine one way.
#ifndef CONTROL_RULE_DEGREES_HPP
#define CONTROL_RULE_DEGREES_HPP

#include <cstddef>

#include "control/units.hpp"
#include "tsk.hpp"

namespace control {

/// The one-input partition engine: degrees[i] for term (= rule) i at x; returns the rule count.
/// The degrees are the engine's own (tsk::PartitionEngine::for_each_fired); only the terms whose
/// support holds x are evaluated.
template <typename S, std::size_t N, std::size_t O>
std::size_t rule_degrees(const tsk::PartitionEngine<S, N, O>& engine, S x, S* degrees) noexcept {
  for (std::size_t i = 0; i < engine.num_terms(); ++i) degrees[i] = S(0);
  engine.for_each_fired(x, [degrees](tsk::Index i, S w) { degrees[i] = w; });
  return engine.num_terms();
}

/// The general engine: degrees[r] for rule r at inputs[0 .. num_inputs()); returns the rule count.
template <typename S, std::size_t I, std::size_t O, std::size_t N, std::size_t R>
std::size_t rule_degrees(const tsk::Engine<S, I, O, N, R>& engine, const S* inputs,
                         S* degrees) noexcept {
  S x[I] = {};
  bool usable = true;
  for (std::size_t i = 0; i < engine.num_inputs(); ++i) {
    const tsk::InputOptions<S>& in = engine.input(static_cast<tsk::Index>(i));
    usable = usable && finite(inputs[i]);
    x[i] = usable && in.clamp ? clamp(inputs[i], in.min, in.max) : inputs[i];
  }
  S mu[N] = {};
  for (std::size_t t = 0; usable && t < engine.num_terms(); ++t) {
    const auto k = static_cast<tsk::Index>(t);
    mu[t] = tsk::membership(engine.term(k), x[engine.term_input(k)]);
  }
  for (std::size_t r = 0; r < engine.num_rules(); ++r) {
    const auto& rule = engine.rule(static_cast<tsk::Index>(r));
    const S w =
        usable ? rule.weight * tsk::detail::antecedent(rule, mu, engine.conjunction()) : S(0);
    degrees[r] = tsk::detail::fires(w, engine.firing_threshold()) ? w : S(0);
  }
  return engine.num_rules();
}

/// The rules that fire, with their normalised degrees ξ = w / Σw (the fuzzy basis functions):
/// rule[k] and xi[k] for k < count.
template <typename T, std::size_t N>
struct FiredRules {
  std::size_t count = 0;
  tsk::Index rule[N] = {};
  T xi[N] = {};
};

namespace detail {
/// Divides the collected degrees by their total; false (and count 0) when nothing fired.
template <typename T, std::size_t N>
bool normalise(FiredRules<T, N>& f) noexcept {
  T total = T(0);
  for (std::size_t k = 0; k < f.count; ++k) total += f.xi[k];
  if (!(total > T(0))) {
    f.count = 0;
    return false;
  }
  for (std::size_t k = 0; k < f.count; ++k) f.xi[k] /= total;
  return true;
}
}  // namespace detail

/// The firing rules of the partition engine at x: only the terms whose support holds x are
/// evaluated (two where neighbours overlap). False when none fires.
template <typename T, typename S, std::size_t M, std::size_t O, std::size_t N>
bool fired_rules(const tsk::PartitionEngine<S, M, O>& engine, S x, FiredRules<T, N>& f) noexcept {
  f.count = 0;
  engine.for_each_fired(x, [&f](tsk::Index i, S w) {
    if (f.count < N) {
      f.rule[f.count] = i;
      f.xi[f.count++] = static_cast<T>(w);
    }
  });
  return detail::normalise(f);
}

/// The firing rules of the general engine at inputs[0 .. num_inputs()). False when none fires.
template <typename T, typename S, std::size_t I, std::size_t O, std::size_t M, std::size_t R,
          std::size_t N>
bool fired_rules(const tsk::Engine<S, I, O, M, R>& engine, const S* inputs,
                 FiredRules<T, N>& f) noexcept {
  S w[R] = {};
  const std::size_t rules = rule_degrees(engine, inputs, w);
  f.count = 0;
  for (std::size_t r = 0; r < rules && f.count < N; ++r) {
    if (w[r] > S(0)) {
      f.rule[f.count] = static_cast<tsk::Index>(r);
      f.xi[f.count++] = static_cast<T>(w[r]);
    }
  }
  return detail::normalise(f);
}

/// The rule capacity of an engine layout (the size a caller's degrees array needs).
template <typename Engine>
struct RuleCapacity;
template <typename S, std::size_t N, std::size_t O>
struct RuleCapacity<tsk::PartitionEngine<S, N, O>> {
  static constexpr std::size_t value = N;
};
template <typename S, std::size_t I, std::size_t O, std::size_t N, std::size_t R>
struct RuleCapacity<tsk::Engine<S, I, O, N, R>> {
  static constexpr std::size_t value = R;
};

}  // namespace control

#endif  // CONTROL_RULE_DEGREES_HPP
