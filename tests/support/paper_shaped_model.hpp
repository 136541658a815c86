// paper_shaped_model.hpp — the paper-shaped test system as a firmware model.
//
// paper_shaped.hpp: the paper's structure with illustrative numbers (e-only
// consequents, u1 slopes + to −, u2 the other way). Not designed for the plant — its
// large-error rules push the wrong way — so it is not flown; it stays as a reference shape for
// tests and timing comparisons.
#ifndef TSK_TESTS_PAPER_SHAPED_MODEL_HPP
#define TSK_TESTS_PAPER_SHAPED_MODEL_HPP

#include <cstddef>

#include "core/tsk_model.hpp"
#include "paper_shaped.hpp"

namespace fw {

constexpr TskModel make_paper_shaped_model() noexcept {
  static_assert(paper_shaped::kTerms == kTskTerms && paper_shaped::kOutputs == kTskRotors,
                "the paper-shaped system must have the firmware's shape");
  TskModel m{};
  m.range_deg = static_cast<float>(paper_shaped::kRangeDeg);
  const auto& t = paper_shaped::kTable<float>;
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    m.peak_deg[i] = t.peak[i];
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      m.rule[i][j] = TskRuleConsequent{t.offset[i][j], t.slope[i][j], 0.0f, 0.0f};
    }
  }
  m.fallback_pct[0] = t.offset[kTskTerms / 2][0];  // zero error's consequents
  m.fallback_pct[1] = t.offset[kTskTerms / 2][1];
  m.rate_filter_s = 0.0f;
  m.integral_limit_deg_s = 20.0f;
  m.integral_band_deg = 1e9f;
  return m;
}

inline constexpr TskModel kPaperShapedModel = make_paper_shaped_model();

}  // namespace fw

#endif  // TSK_TESTS_PAPER_SHAPED_MODEL_HPP
