// bicopter/report/paper_results.hpp — the paper's reported numbers and the project's targets, read
// from data/paper_results.toml (one source note per number; see that file's header).
#ifndef BICOPTER_REPORT_PAPER_RESULTS_HPP
#define BICOPTER_REPORT_PAPER_RESULTS_HPP

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bicopter/report/targets.hpp"

namespace bicopter {

struct PaperValue {
  std::optional<double> value;
  std::optional<double> std;  ///< for batch statistics (mean ± std)
  std::string text;           ///< display override, e.g. a bound
  std::string source;
  std::string display() const;  ///< text, else "value" or "value ± std"
};

struct PaperExperiment {
  std::map<std::string, PaperValue> metrics;  ///< metrics.json key → reported value
  std::vector<std::string> notes;             ///< the paper's own inconsistencies, caveats
};

/// One row of the paper's Table 9 (literature; each on its own plant and conventions).
struct LiteratureRow {
  std::string ref, method, validation, rmse, iae, se, os, st, source;
};

struct PaperResults {
  std::string citation, signal, targets_source;
  std::map<std::string, PaperExperiment> experiments;
  std::vector<LiteratureRow> literature;
  Targets targets;
  /// The reported value of `metric` in `experiment`, or nullptr ("not reported").
  const PaperValue* find(const std::string& experiment, const std::string& metric) const;
};

/// Throws bicopter::InputError (file:line:col) on a missing file, bad TOML, an unknown key or a
/// missing target.
PaperResults load_paper_results(const std::string& path);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_PAPER_RESULTS_HPP
