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
template <typename S, std::size_t N, std::size_t O>
std::size_t rule_degrees(const tsk::PartitionEngine<S, N, O>& engine, S x, S* degrees) noexcept {
  const tsk::InputOptions<S>& in = engine.input();
  const bool usable = finite(x);
  if (usable && in.clamp) x = clamp(x, in.min, in.max);
  for (std::size_t i = 0; i < engine.num_terms(); ++i) {
    const auto t = static_cast<tsk::Index>(i);
    const S w = usable ? tsk::membership(engine.term(t), x) * engine.weight(t) : S(0);
    degrees[i] = tsk::detail::fires(w, engine.firing_threshold()) ? w : S(0);
  }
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
