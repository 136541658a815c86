// bicopter/report/goals_section.hpp — the comparison's verdict on the best TSK against the
// tuned baselines: the shared cost, the estimate's RMSE in every tracking case, the control
// effort against PID's and the overshoot on the saturating step, each met or missed with the
// figures of the run (docs/tuning.md, "Against the goals").
#ifndef BICOPTER_REPORT_GOALS_SECTION_HPP
#define BICOPTER_REPORT_GOALS_SECTION_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "bicopter/report/document.hpp"
#include "bicopter/report/suite_run.hpp"

namespace bicopter {

struct TuningRank;  // bicopter/report/tuning_ranking.hpp

/// The bound on the best TSK's overshoot on the 10° step, whose first 0.1 s saturate the rotors.
inline constexpr double kStepOvershootBoundPct = 5.0;

/// Whether a controller kind (its name(): "tsk", "tsk2", "pdc_tsk", ...) is a TSK.
bool is_tsk_kind(const std::string& kind);

/// The best TSK: the TSK with the lowest tuning rank; runs.size() when no TSK is ranked.
std::size_t best_tsk(const std::vector<SuiteRun>& runs, const std::vector<TuningRank>& tunings);

struct GoalCheck {
  std::string goal;
  std::string verdict;  ///< "met", "missed", or "not judged" (no baseline to judge against)
  std::string figures;  ///< the best TSK's figures against the baseline's, case by case
};

/// The four goals for runs[best] against the ranked controllers that are not TSKs.
std::vector<GoalCheck> check_goals(const std::vector<SuiteRun>& runs,
                                   const std::vector<TuningRank>& tunings, std::size_t best);

/// A level-3 section with check_goals()'s table; nothing when no TSK is ranked.
void add_goals_section(Document& doc, const std::vector<SuiteRun>& runs,
                       const std::vector<TuningRank>& tunings);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_GOALS_SECTION_HPP
