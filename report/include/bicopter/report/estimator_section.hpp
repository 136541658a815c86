// bicopter/report/estimator_section.hpp — the report's "what limits the true-angle figures"
// section: how far the estimate the controller sees is from the true angle, and the same tracking
// cases rerun with a bias-estimating Kalman filter (a sensitivity study; the defaults stay as they
// are).
#ifndef BICOPTER_REPORT_ESTIMATOR_SECTION_HPP
#define BICOPTER_REPORT_ESTIMATOR_SECTION_HPP

#include <string>
#include <vector>

#include "bicopter/report/document.hpp"
#include "bicopter/report/suite_run.hpp"

namespace bicopter {

/// The overrides of the sensitivity run (estimator.kind = "kalman_bias" and its gyro sigma).
const std::vector<std::string>& kalman_bias_overrides();

/// √mean (θ̂ − θ)² of a trial [deg].
double estimation_rms_deg(const sim::Trace& t);

/// Adds the section (a level-3 heading ending in `title`); `with_kalman` is the same controller on
/// the tracking cases with kalman_bias_overrides() (may have no outcomes, then only the first
/// table is written).
void add_estimator_section(Document& doc, const SuiteRun& main, const SuiteRun& with_kalman,
                           const std::string& title);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_ESTIMATOR_SECTION_HPP
