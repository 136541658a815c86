// The "what limits the true-angle figures" section: the estimation error it reports, and its
// table (one row per tracking case, the Kalman columns only when that run exists).
#include <gtest/gtest.h>

#include <cmath>

#include "bicopter/report/estimator_section.hpp"

namespace bicopter {
namespace {

ExperimentOutcome tracking(const std::string& id, double rmse_true, double rmse_est) {
  ExperimentOutcome o;
  o.spec = {id, ExperimentKind::Tracking, id};
  o.result.truth.rmse_deg = rmse_true;
  o.result.estimate.rmse_deg = rmse_est;
  o.result.trace.theta_deg = {0.0, 1.0, 2.0, 3.0};
  o.result.trace.theta_est_deg = {0.3, 0.7, 2.3, 2.7};  // ±0.3° off
  return o;
}

TEST(EstimatorSection, EstimationRmsIsTheRmsOfEstimateMinusTruth) {
  const ExperimentOutcome o = tracking("t", 1.0, 0.5);
  EXPECT_NEAR(estimation_rms_deg(o.result.trace), 0.3, 1e-12);
  EXPECT_TRUE(std::isnan(estimation_rms_deg(sim::Trace{})));
}

TEST(EstimatorSection, OneRowPerTrackingCase) {
  SuiteRun main;
  main.outcomes = {tracking("track_10", 0.676, 0.255), tracking("track_20", 0.826, 0.43)};
  ExperimentOutcome step = tracking("step_10", 1.7, 1.6);
  step.spec.kind = ExperimentKind::Step;
  main.outcomes.push_back(step);
  SuiteRun kalman;
  kalman.outcomes = {tracking("track_10", 0.538, 0.204)};
  Document doc;
  add_estimator_section(doc, main, kalman, "tsk on the reference bench");
  const std::string md = doc.markdown();
  EXPECT_NE(md.find("| track_10 | 0.676 | 0.255 | 0.300 | 0.538 | 0.204 | 0.300 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| track_20 | 0.826 | 0.430 | 0.300 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("step_10"), std::string::npos);
  EXPECT_NE(md.find("### What limits the true-angle figures — tsk on the reference bench"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace bicopter
