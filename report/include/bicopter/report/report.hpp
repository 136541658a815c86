// bicopter/report/report.hpp — the reproduce report and the comparison, as Documents plus summary
// JSON.
//
// Run directories: `reproduce` writes a controller's runs on a bench into
// <out>/<bench>/<controller>/<id>/ (RunPlace::dir); `compare` writes every controller's runs into
// <out>/compare/<label>/<id>/. Figures go to <out>/figures/.
#ifndef BICOPTER_REPORT_REPORT_HPP
#define BICOPTER_REPORT_REPORT_HPP

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bicopter/report/document.hpp"
#include "bicopter/report/paper_results.hpp"
#include "bicopter/report/suite_run.hpp"

namespace bicopter {

struct TuningRank;  // bicopter/report/tuning_ranking.hpp

/// The paper's metrics, in the order of its Table 9 plus the maximum error.
struct MetricRow {
  const char* key;  ///< the metric's name in sim::kMetricFields
  const char* label;
  const char* short_label;  ///< in the comparison's table and sentences
  const char* unit;
  const char* format;
};
inline constexpr MetricRow kPaperMetrics[] = {
    {"rmse_deg", "RMSE", "RMSE", "°", "%.4f"},
    {"iae_deg_s", "IAE", "IAE", "°·s", "%.4f"},
    {"steady_state_error_deg", "SE", "SE", "°", "%.4f"},
    {"overshoot_pct", "OS", "OS", "%", "%.3f"},
    {"settling_time_s", "ST (2 %)", "ST", "s", "%.3f"},
    {"max_abs_error_deg", "max |e|", "max |e|", "°", "%.4f"},
};

/// "mean ± std" for a batch, the value for a single trial; `estimate` picks the estimate's
/// metrics, else the true angle's.
std::string value_cell(const ExperimentResult& r, const MetricRow& m, bool estimate);

/// Where `compare` wrote a controller's run of an experiment, relative to its report.
std::string run_dir(const SuiteRun& run, const std::string& id);

/// Where a suite is shown in the report and written beside it.
struct RunPlace {
  std::string title;  ///< e.g. "paper_tsk on the reference bench"
  std::string dir;  ///< its run directories' parent, relative to the report ("reference/paper_tsk")
  std::string tag;  ///< prefix of its figure files ("reference_paper_tsk")
};

/// The heading of experiment `id` in `place`'s sections (links point at its anchor_of()).
std::string experiment_heading(const RunPlace& place, const std::string& id);

/// The sections of one suite in `bicopter reproduce`: a level-2 heading (place.title), the
/// summary table, then per experiment the paper beside ours, pass/miss and the figures.
void add_reproduce_sections(Document& doc, const SuiteRun& run, const PaperResults& paper,
                            const RunPlace& place);

/// The comparison sections (Table 9-style tables, overlays, stability, wins and losses, the
/// literature table). `reference` indexes the TSK controller the sentences are about;
/// `tunings[i]` is runs[i]'s place in the tuning ranking (rank_tunings).
void add_comparison_sections(Document& doc, const std::vector<SuiteRun>& runs,
                             std::size_t reference, const PaperResults& paper,
                             const std::vector<TuningRank>& tunings);

/// summary.json's "experiments" object for one controller's suite.
nlohmann::json experiments_json(const SuiteRun& run, const PaperResults& paper);
/// The "comparison" object; each controller's `tuning_rank` (null when not ranked) and
/// `not_ranked` (why) are from `tunings`; `best_tsk` and `best_tsk_goals` are check_goals()'s
/// (bicopter/report/goals_section.hpp).
nlohmann::json comparison_json(const std::vector<SuiteRun>& runs, std::size_t reference,
                               const std::vector<TuningRank>& tunings);

/// Which run the win/lose sentences are about: the one whose profile is `preferred`, else the
/// first TSK controller, else the first.
std::size_t pick_reference(const std::vector<SuiteRun>& runs, const std::string& preferred);

/// The sentence saying where runs[reference] wins and loses on experiment `id` (lower is better
/// for every metric; a missing value counts as worst).
std::string wins_and_losses(const std::vector<SuiteRun>& runs, std::size_t reference,
                            const std::string& id);

/// The host's CPU model (from /proc/cpuinfo), or "unknown host".
std::string host_cpu();

}  // namespace bicopter

#endif  // BICOPTER_REPORT_REPORT_HPP
