// bicopter/report/forced_readings.hpp — the report's section on the two readings of the paper's
// forced-rotor test: each robustness run in "override" (the split replaces the controller's
// command) beside the same run in "additive" (the split is added to a controller that keeps
// running), their maximum deviations against the paper's bound, and which reading the bound
// supports.
#ifndef BICOPTER_REPORT_FORCED_READINGS_HPP
#define BICOPTER_REPORT_FORCED_READINGS_HPP

#include <string>
#include <vector>

#include "bicopter/report/document.hpp"
#include "bicopter/report/suite_run.hpp"

namespace bicopter {

/// The additive twin of a robustness experiment: "<id>_additive".
std::string additive_twin(const std::string& override_id);

/// A suite and what the report calls it ("paper_tsk on the reference bench").
struct TitledRun {
  std::string title;
  const SuiteRun* run;
};

/// Adds the section when a run holds at least one override/additive pair: one table of every
/// run's pairs and, per run, which reading the bound supports; bound_deg is the paper's maximum
/// deviation (3.81°).
void add_forced_readings_section(Document& doc, const std::vector<TitledRun>& runs,
                                 double bound_deg);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_FORCED_READINGS_HPP
