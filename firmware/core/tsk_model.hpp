// core/tsk_model.hpp — a 15-rule, two-rotor TSK controller as plain data.
//
// The form a generated model takes on the target, and the simulator's model form
// (models/*.toml, sim/tsk_controller.hpp): one premise input, the error e = r − θ̂ [deg], covered
// by 15 terms given by their peaks (the first and last are the open shoulders' inner corners,
// the rest triangles between their neighbours); rule i's consequent for rotor j is
//   u_j = offset + a_e·e + a_d·ė + a_i·∫e        [duty-%]
// (the paper's design has a_d = a_i = 0). build_engine() turns it into the heap-free
// tsk::PartitionEngine the loop evaluates.
#ifndef FW_CORE_TSK_MODEL_HPP
#define FW_CORE_TSK_MODEL_HPP

#include <cstddef>

#include "tsk.hpp"

namespace fw {

constexpr std::size_t kTskTerms = 15;
constexpr std::size_t kTskRotors = 2;
// Engine outputs: 0-1 offset + a_e·e per rotor; 2-3 the weighted a_d; 4-5 the weighted a_i.
// Since ė and ∫e are the same in every rule, Σμ(a_d ė)/Σμ = ė·(Σμ a_d/Σμ): two constant
// consequents per extra input give the exact weighted average with the one-input fast path.
constexpr std::size_t kTskOutputs = 3 * kTskRotors;
using TskEngine = tsk::PartitionEngine<float, kTskTerms, kTskOutputs>;

struct TskRuleConsequent {
  float offset_pct;
  float error_pct_per_deg;
  float rate_pct_per_deg_s;
  float integral_pct_per_deg_s;
};

struct TskModel {
  float range_deg;  // the input is clamped to ±range_deg
  float peak_deg[kTskTerms];
  TskRuleConsequent rule[kTskTerms][kTskRotors];
  float fallback_pct[kTskRotors];  // output when the input is unusable
  float rate_filter_s;             // first-order filter on the backward difference of e
  float integral_limit_deg_s;      // |∫e| clamp
  float integral_band_deg;         // ∫e accumulates only while |e| < band
};

inline tsk::Term<float> model_term(const TskModel& m, std::size_t i) noexcept {
  const float* p = m.peak_deg;
  if (i == 0) return tsk::left_shoulder(p[0], p[1]);
  if (i == kTskTerms - 1) return tsk::right_shoulder(p[kTskTerms - 2], p[kTskTerms - 1]);
  return tsk::triangle(p[i - 1], p[i], p[i + 1]);
}

inline bool valid_signal_settings(const TskModel& m) noexcept {
  return m.rate_filter_s >= 0.0f && m.rate_filter_s <= 1.0f && m.integral_limit_deg_s >= 0.0f &&
         m.integral_limit_deg_s <= 1e4f && m.integral_band_deg >= 0.0f && m.range_deg > 0.0f;
}

inline tsk::Status build_engine(const TskModel& m, TskEngine& e) noexcept {
  e = TskEngine{};
  if (!valid_signal_settings(m)) return tsk::Status::InvalidParameter;
  e.set_input({-m.range_deg, m.range_deg, true});
  for (std::size_t o = 0; o < kTskOutputs; ++o) {
    tsk::OutputOptions<float> out;
    out.fallback = o < kTskRotors ? m.fallback_pct[o] : 0.0f;  // no rate/integral on fallback
    e.add_output(out);
  }
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    const tsk::Index t = e.add_term(model_term(m, i));
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      const TskRuleConsequent& c = m.rule[i][j];
      e.set_linear(t, static_cast<tsk::Index>(j), c.error_pct_per_deg, c.offset_pct);
      e.set_constant(t, static_cast<tsk::Index>(kTskRotors + j), c.rate_pct_per_deg_s);
      e.set_constant(t, static_cast<tsk::Index>(2 * kTskRotors + j), c.integral_pct_per_deg_s);
    }
  }
  return e.validate();
}

}  // namespace fw

#endif  // FW_CORE_TSK_MODEL_HPP
