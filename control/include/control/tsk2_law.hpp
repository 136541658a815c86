// control/tsk2_law.hpp — the two-input TSK: premises on e and ė, a grid of rules.
//
// Rule (i, k) reads "IF e is E_i AND ė is D_k THEN u_j = offset + a_e·e + a_d·ė + a_i·∫e" for
// each rotor j [duty-%]: a partition of e [deg] and one of the (filtered) ė [deg/s] span a grid,
// and the consequents draw a control surface u_j(e, ė) instead of the one-input TSK's curve
// u_j(e) plus a common rate term. The conjunction is the product, so on two partitions (degrees
// summing to 1 on each input) the degrees of the grid sum to 1 as well and the surface blends
// the four planes around (e, ė) bilinearly. e and ė are clamped into their inputs' ranges before
// inference, so a noise spike in ė moves the command no further than the partition's edge.
//
// The law is the one-input TSK's (control/tsk_law.hpp: signals, anti-windup, clamping, fallback)
// over this engine: the engine sees (e, ė, ∫e) and gives each rotor's duty. The rule base is
// built as a general tsk::Engine (Tsk2RuleBase: from a model on the desktop, from a generated
// header on the target) and compiled into the grid fast path (tsk::GridEngine, Tsk2Engine),
// which gives the same outputs bit for bit and evaluates four rules instead of all.
#ifndef CONTROL_TSK2_LAW_HPP
#define CONTROL_TSK2_LAW_HPP

#include <cstddef>

#include "control/tsk_law.hpp"
#include "tsk.hpp"

namespace control {

/// Capacities of the grid: up to 7 terms on e, 5 on ė, one rule per pair (the shipped design's
/// size; the engine's storage, about 1.8 KB in float, is static RAM on the target).
constexpr std::size_t kTsk2MaxErrorTerms = 7;
constexpr std::size_t kTsk2MaxRateTerms = 5;
constexpr std::size_t kTsk2MaxRules = kTsk2MaxErrorTerms * kTsk2MaxRateTerms;

/// Inputs e, ė, ∫e (premises on the first two); outputs rotor 1, rotor 2 duty-%.
template <typename S>
using Tsk2RuleBase =
    tsk::Engine<S, 3, kRotors, kTsk2MaxErrorTerms + kTsk2MaxRateTerms, kTsk2MaxRules>;
/// The same rules as the grid fast path the law evaluates.
template <typename S>
using Tsk2Engine = tsk::GridEngine<S, 3, kRotors, kTsk2MaxErrorTerms, kTsk2MaxRateTerms>;

/// A two-input TSK as plain data, the form the firmware stores it in (`bicopter design
/// --firmware-header` writes one from a two-input design): the terms of e and of ė, left to
/// right, and rule (i, k)'s consequents at [i·rate_terms + k][rotor] = {offset, a_e, a_d, a_i}.
template <typename S>
struct Tsk2Model {
  std::size_t error_terms, rate_terms;
  tsk::Term<S> error[kTsk2MaxErrorTerms];
  tsk::Term<S> rate[kTsk2MaxRateTerms];
  S error_range[2], rate_range[2];  ///< e and ė are clamped into these
  S integral_limit;                 ///< ∫e's informative range (±)
  S consequent[kTsk2MaxRules][kRotors][4];
  S fallback_pct[kRotors];
};

/// The rule base of a model: inputs e, ė (clamped), ∫e; product conjunction; every rule of
/// positive degree fires. The same builder calls, in the same order, as the desktop's from the
/// model's FLL file, so the two engines are the same.
template <typename S>
constexpr tsk::Status build_tsk2(const Tsk2Model<S>& m, Tsk2RuleBase<S>& e) noexcept {
  e = Tsk2RuleBase<S>{};
  if (m.error_terms > kTsk2MaxErrorTerms || m.rate_terms > kTsk2MaxRateTerms)
    return tsk::Status::CapacityExceeded;
  e.set_conjunction(tsk::Conjunction::Product);
  e.set_firing_threshold(S(0));
  e.add_input({m.error_range[0], m.error_range[1], true});
  e.add_input({m.rate_range[0], m.rate_range[1], true});
  e.add_input({-m.integral_limit, m.integral_limit, false});
  for (std::size_t i = 0; i < m.error_terms; ++i) e.add_term(0, m.error[i]);
  for (std::size_t k = 0; k < m.rate_terms; ++k) e.add_term(1, m.rate[k]);
  for (std::size_t j = 0; j < kRotors; ++j) {
    tsk::OutputOptions<S> out;
    out.fallback = m.fallback_pct[j];
    out.min = S(0);
    out.max = S(100);
    e.add_output(out);
  }
  for (std::size_t i = 0; i < m.error_terms; ++i) {
    for (std::size_t k = 0; k < m.rate_terms; ++k) {
      const tsk::Index r = e.add_rule();
      e.add_condition(r, static_cast<tsk::Index>(i));
      e.add_condition(r, static_cast<tsk::Index>(m.error_terms + k));
      for (std::size_t j = 0; j < kRotors; ++j) {
        const S* c = m.consequent[i * m.rate_terms + k][j];
        const S coefficients[3] = {c[1], c[2], c[3]};
        e.set_linear(r, static_cast<tsk::Index>(j), coefficients, 3, c[0]);
      }
    }
  }
  return e.validate();
}

/// Builds the rule base from a model (a temporary) and compiles it into the grid engine `g`;
/// anything but Ok leaves `g` invalid. Usable in a constant expression: a firmware build
/// compiles its profile's engine this way, so the target carries no builder.
template <typename S>
constexpr tsk::Status compile_tsk2(const Tsk2Model<S>& m, Tsk2Engine<S>& g) noexcept {
  Tsk2RuleBase<S> rules{};
  const tsk::Status s = build_tsk2(m, rules);
  const tsk::Status compiled = g.compile(rules);  // invalid unless s is Ok
  return s != tsk::Status::Ok ? s : compiled;
}

template <typename T, typename S, std::size_t I, std::size_t O, std::size_t A, std::size_t B>
tsk::Status evaluate_consequents(const tsk::GridEngine<S, I, O, A, B>& engine,
                                 const ErrorSignals<T>& s, T e, T (&u)[kRotors]) noexcept {
  return evaluate_full<S>(engine, s, e, u);
}

/// The two-input TSK law; the engine may run in another scalar than the loop.
template <typename T, typename S = T>
using Tsk2Law = TskLaw<T, Tsk2Engine<S>>;

}  // namespace control

#endif  // CONTROL_TSK2_LAW_HPP
