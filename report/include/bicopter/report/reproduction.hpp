// bicopter/report/reproduction.hpp — the sections of `bicopter reproduce` that span every bench and
// controller: the headline (the paper's figures, measured through its MPU6050, beside ours on the
// simulated estimate, with the true angle beside that), the checks of the reproduction (met / not
// met, computed from the numbers) and the Monte Carlo statistics.
#ifndef BICOPTER_REPORT_REPRODUCTION_HPP
#define BICOPTER_REPORT_REPRODUCTION_HPP

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bicopter/report/document.hpp"
#include "bicopter/report/paper_results.hpp"
#include "bicopter/report/report.hpp"
#include "bicopter/report/suite_run.hpp"
#include "sim/bench_file.hpp"

namespace bicopter {

/// One controller's suite on one bench, and where the report shows and writes it.
struct BenchRun {
  std::string bench_label;  ///< the bench file's name without .toml, made unique
  sim::BenchInfo bench;
  SuiteRun run;
  SuiteRun kalman;  ///< the same controller on the tracking cases with kalman_bias_overrides()
  RunPlace place;
};

/// The paper's tracking figures for experiment `id` as limits: each metric the paper reports for
/// that case, the project's target (paper.targets) for a metric it does not report.
Targets paper_limits(const PaperResults& paper, const std::string& id);

/// One line of the reproduction's checks.
struct ReproductionCheck {
  std::string bench, controller;
  std::string what;  ///< what is checked, e.g. "track_10 on the estimate, against the paper"
  Verdict verdict;
  std::string ours;  ///< our figures, as the table prints them
};

/// Per bench and controller: every tracking case on the estimate against paper_limits() (RMSE,
/// overshoot, steady error, max |e|), one line that says whether all of them were met, and one
/// line for the Monte Carlo batches: no trial touched a stop, and every trial's
/// final_max_abs_error_deg (|e| over its steady window) is below paper.targets.mc_final_error_deg
/// on the estimate and on the true angle.
std::vector<ReproductionCheck> reproduction_checks(const std::vector<BenchRun>& runs,
                                                   const PaperResults& paper);

void add_headline_section(Document& doc, const std::vector<BenchRun>& runs,
                          const PaperResults& paper);
void add_checks_section(Document& doc, const std::vector<ReproductionCheck>& checks);
void add_monte_carlo_section(Document& doc, const std::vector<BenchRun>& runs,
                             const PaperResults& paper);

nlohmann::json checks_json(const std::vector<ReproductionCheck>& checks);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_REPRODUCTION_HPP
