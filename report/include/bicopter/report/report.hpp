// bicopter/report/report.hpp — the reproduce report and the comparison, as Documents plus summary
// JSON.
//
// Run directories: the reference controller's runs live in <out>/<id>/; every compared
// controller's runs in <out>/compare/<label>/<id>/ (the reference's comparison entries point
// at its own <id>/ directories when `reproduce` wrote them). Figures go to <out>/figures/.
#ifndef BICOPTER_REPORT_REPORT_HPP
#define BICOPTER_REPORT_REPORT_HPP

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bicopter/report/document.hpp"
#include "bicopter/report/paper_results.hpp"
#include "bicopter/report/suite_run.hpp"

namespace bicopter {

/// Where a controller's run of an experiment was written, relative to the report.
std::string run_dir(const SuiteRun& run, const std::string& id, bool is_reference_of_report);

/// The per-experiment sections of `bicopter reproduce` (paper beside ours, pass/miss, figures).
void add_reproduce_sections(Document& doc, const SuiteRun& run, const PaperResults& paper);

/// The comparison sections (Table 9-style tables, overlays, stability, wins and losses, the
/// literature table). `reference` indexes the TSK controller the sentences are about;
/// `reproduce_layout` says whether runs[reference] lives in <out>/<id>/.
void add_comparison_sections(Document& doc, const std::vector<SuiteRun>& runs,
                             std::size_t reference, const PaperResults& paper,
                             bool reproduce_layout);

/// summary.json's "experiments" object for one controller's suite.
nlohmann::json experiments_json(const SuiteRun& run, const PaperResults& paper);
/// The "comparison" object.
nlohmann::json comparison_json(const std::vector<SuiteRun>& runs, std::size_t reference);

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
