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
// over this engine: the engine sees (e, ė, ∫e) and gives each rotor's duty.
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
using Tsk2Engine =
    tsk::Engine<S, 3, kRotors, kTsk2MaxErrorTerms + kTsk2MaxRateTerms, kTsk2MaxRules>;

/// The two-input TSK law; the engine may run in another scalar than the loop.
template <typename T, typename S = T>
using Tsk2Law = TskLaw<T, Tsk2Engine<S>>;

}  // namespace control

#endif  // CONTROL_TSK2_LAW_HPP
