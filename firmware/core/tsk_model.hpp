// core/tsk_model.hpp — a 15-rule, two-rotor TSK controller as plain data.
//
// The form a generated model takes on the target, and the simulator's model form
// (models/*.toml, sim/tsk_controller.hpp): one premise input, the error e = r − θ̂ [deg], covered
// by 15 terms given by their peaks (the first and last are the open shoulders' inner corners,
// the rest triangles between their neighbours); rule i's consequent for rotor j is
//   u_j = offset + a_e·e + a_d·ė + a_i·∫e        [duty-%]
// (the paper's design has a_d = a_i = 0). build_engine() turns it into the heap-free
// tsk::PartitionEngine the loop evaluates.
//
// The model's scalar S is the engine's: float (TskModel), or tsk::q16_16 for targets without
// an FPU (`bicopter design --firmware-header ... --scalar q16_16` writes that form, with raw
// Q16.16 constants, so the target converts nothing).
#ifndef FW_CORE_TSK_MODEL_HPP
#define FW_CORE_TSK_MODEL_HPP

#include <cstddef>
#include <cstdint>

#include "tsk.hpp"

namespace fw {

constexpr std::size_t kTskTerms = 15;
constexpr std::size_t kTskRotors = 2;
// Engine outputs: 0-1 offset + a_e·e per rotor; 2-3 the weighted a_d; 4-5 the weighted a_i.
// Since ė and ∫e are the same in every rule, Σμ(a_d ė)/Σμ = ė·(Σμ a_d/Σμ): two constant
// consequents per extra input give the exact weighted average with the one-input fast path.
constexpr std::size_t kTskOutputs = 3 * kTskRotors;
template <typename S>
using BasicTskEngine = tsk::PartitionEngine<S, kTskTerms, kTskOutputs>;
using TskEngine = BasicTskEngine<float>;

template <typename S>
struct BasicTskRuleConsequent {
  S offset_pct;
  S error_pct_per_deg;
  S rate_pct_per_deg_s;
  S integral_pct_per_deg_s;
};

template <typename S>
struct BasicTskModel {
  S range_deg;  // the input is clamped to ±range_deg
  S peak_deg[kTskTerms];
  BasicTskRuleConsequent<S> rule[kTskTerms][kTskRotors];
  S fallback_pct[kTskRotors];  // output when the input is unusable
  S rate_filter_s;             // first-order filter on the backward difference of e
  S integral_limit_deg_s;      // |∫e| clamp
  S integral_band_deg;         // ∫e accumulates only while |e| < band
};

using TskRuleConsequent = BasicTskRuleConsequent<float>;
using TskModel = BasicTskModel<float>;

/// A Q16.16 constant from its raw integer (raw / 65536), as generated fixed-point models write
/// them.
constexpr tsk::q16_16 q16(std::int32_t raw) noexcept { return tsk::q16_16::from_raw(raw); }

/// The model in another scalar (rounded to nearest; constexpr, so a compile-time model stays
/// one).
template <typename To, typename From>
constexpr BasicTskModel<To> convert_model(const BasicTskModel<From>& m) noexcept {
  auto c = [](From x) { return static_cast<To>(x); };
  BasicTskModel<To> r{};
  r.range_deg = c(m.range_deg);
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    r.peak_deg[i] = c(m.peak_deg[i]);
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      const BasicTskRuleConsequent<From>& k = m.rule[i][j];
      r.rule[i][j] = {c(k.offset_pct), c(k.error_pct_per_deg), c(k.rate_pct_per_deg_s),
                      c(k.integral_pct_per_deg_s)};
    }
  }
  for (std::size_t j = 0; j < kTskRotors; ++j) r.fallback_pct[j] = c(m.fallback_pct[j]);
  r.rate_filter_s = c(m.rate_filter_s);
  r.integral_limit_deg_s = c(m.integral_limit_deg_s);
  r.integral_band_deg = c(m.integral_band_deg);
  return r;
}

template <typename S>
constexpr tsk::Term<S> model_term(const BasicTskModel<S>& m, std::size_t i) noexcept {
  const S* p = m.peak_deg;
  if (i == 0) return tsk::left_shoulder(p[0], p[1]);
  if (i == kTskTerms - 1) return tsk::right_shoulder(p[kTskTerms - 2], p[kTskTerms - 1]);
  return tsk::triangle(p[i - 1], p[i], p[i + 1]);
}

template <typename S>
constexpr bool valid_signal_settings(const BasicTskModel<S>& m) noexcept {
  return m.rate_filter_s >= S(0) && m.rate_filter_s <= S(1) && m.integral_limit_deg_s >= S(0) &&
         m.integral_limit_deg_s <= S(10000) && m.integral_band_deg >= S(0) && m.range_deg > S(0);
}

template <typename S>
constexpr tsk::Status build_engine(const BasicTskModel<S>& m, BasicTskEngine<S>& e) noexcept {
  e = BasicTskEngine<S>{};
  if (!valid_signal_settings(m)) return tsk::Status::InvalidParameter;
  e.set_input({-m.range_deg, m.range_deg, true});
  for (std::size_t o = 0; o < kTskOutputs; ++o) {
    tsk::OutputOptions<S> out;
    out.fallback = o < kTskRotors ? m.fallback_pct[o] : S(0);  // no rate/integral on fallback
    e.add_output(out);
  }
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    const tsk::Index t = e.add_term(model_term(m, i));
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      const BasicTskRuleConsequent<S>& c = m.rule[i][j];
      e.set_linear(t, static_cast<tsk::Index>(j), c.error_pct_per_deg, c.offset_pct);
      e.set_constant(t, static_cast<tsk::Index>(kTskRotors + j), c.rate_pct_per_deg_s);
      e.set_constant(t, static_cast<tsk::Index>(2 * kTskRotors + j), c.integral_pct_per_deg_s);
    }
  }
  return e.validate();
}

}  // namespace fw

#endif  // FW_CORE_TSK_MODEL_HPP
