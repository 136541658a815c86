// The reproduction's checks: each tracking case on the estimate against the paper's figure for
// that case (the project's target where the paper gives none), every case at once, and the
// Monte Carlo convergence over all batches; the tables that print them.
#include <gtest/gtest.h>

#include <string>

#include "bicopter/report/reproduction.hpp"

namespace bicopter {
namespace {

PaperResults paper() {
  PaperResults p;
  p.experiments["track_10"].metrics["rmse_deg"] = {0.2049, std::nullopt, "", "§4"};
  p.experiments["track_10"].metrics["overshoot_pct"] = {2.9, std::nullopt, "", "§4"};
  p.experiments["track_10"].metrics["steady_state_error_deg"] = {0.415, std::nullopt, "", "§4"};
  p.experiments["track_10"].metrics["max_abs_error_deg"] = {0.6, std::nullopt, "", "§4"};
  p.experiments["track_12"].metrics["rmse_deg"] = {0.3269, std::nullopt, "", "§4"};
  p.targets.tracking_max_abs_error_deg = 0.86;
  return p;
}

ExperimentOutcome tracking(const std::string& id, double rmse_est, double max_est) {
  ExperimentOutcome o;
  o.spec = {id, ExperimentKind::Tracking, id};
  o.result.estimate.rmse_deg = rmse_est;
  o.result.estimate.overshoot_pct = 1.0;
  o.result.estimate.steady_state_error_deg = 0.1;
  o.result.estimate.max_abs_error_deg = max_est;
  o.result.truth.rmse_deg = 9.0;  // never judged: the checks are on the estimate
  return o;
}

// Misses on different trials: converged = trials − contacts − misses.
ExperimentOutcome batch(int trials, int contacts, int true_misses, int estimate_within) {
  ExperimentOutcome o;
  o.spec = {"mc_x", ExperimentKind::MonteCarlo, "mc_x"};
  const int estimate_misses = trials - estimate_within;
  o.stability = StabilityCount{trials - contacts - true_misses - estimate_misses,
                               trials,
                               contacts,
                               true_misses,
                               estimate_misses,
                               1.0};
  o.result.trials = trials;
  return o;
}

BenchRun bench_run(std::vector<ExperimentOutcome> outcomes) {
  BenchRun b;
  b.bench_label = "reference";
  b.run.label = "improved_tsk";
  b.run.outcomes = std::move(outcomes);
  b.place = {"improved_tsk on the reference bench", "reference/improved_tsk",
             "reference_improved_tsk"};
  return b;
}

TEST(ReproductionChecks, LimitsAreThePapersFigureForTheCaseElseTheTarget) {
  const Targets t10 = paper_limits(paper(), "track_10");
  EXPECT_DOUBLE_EQ(t10.tracking_max_abs_error_deg, 0.6);
  const Targets t12 = paper_limits(paper(), "track_12");
  EXPECT_DOUBLE_EQ(t12.tracking_rmse_deg, 0.3269);
  EXPECT_DOUBLE_EQ(t12.tracking_max_abs_error_deg, 0.86);  // not reported: the target
}

TEST(ReproductionChecks, TrackingOnTheEstimateEveryCaseAndConvergence) {
  struct Case {
    double rmse10, max10, rmse12;
    int contacts, true_misses, estimate_within;
    bool case10, case12, all_cases, converged;
  };
  for (const Case& c : {
           Case{0.2049, 0.6, 0.3269, 0, 0, 50, true, true, true, true},    // at every limit
           Case{0.2050, 0.6, 0.3269, 0, 0, 50, false, true, false, true},  // RMSE just above
           Case{0.2, 0.61, 0.2, 0, 0, 50, false, true, false, true},       // max |e| above
           Case{0.2, 0.5, 0.87, 0, 0, 50, true, false, false, true},       // track_12 RMSE
           Case{0.2, 0.5, 0.2, 1, 0, 50, true, true, true, false},         // a stop contact
           Case{0.2, 0.5, 0.2, 0, 1, 50, true, true, true, false},         // true |e| in the window
           Case{0.2, 0.5, 0.2, 0, 0, 49, true, true, true, false},  // estimate |e| in the window
       }) {
    const std::vector<BenchRun> runs = {bench_run(
        {tracking("track_10", c.rmse10, c.max10), tracking("track_12", c.rmse12, 0.5),
         batch(50, c.contacts, c.true_misses, c.estimate_within), batch(100, 0, 0, 100)})};
    const std::vector<ReproductionCheck> checks = reproduction_checks(runs, paper());
    ASSERT_EQ(checks.size(), 4u);
    EXPECT_EQ(checks[0].what, "track_10 on the estimate");
    EXPECT_EQ(checks[0].verdict.pass(), c.case10) << checks[0].ours;
    EXPECT_EQ(checks[1].verdict.pass(), c.case12) << checks[1].ours;
    EXPECT_EQ(checks[2].verdict.pass(), c.all_cases);
    EXPECT_EQ(checks[3].what, "all 150 Monte Carlo trials converged");
    EXPECT_EQ(checks[3].verdict.pass(), c.converged) << checks[3].ours;
  }
}

TEST(ReproductionChecks, TablesPrintMetOrNotMetAndLinkTheExperiments) {
  const std::vector<BenchRun> runs = {
      bench_run({tracking("track_10", 0.3, 0.5), batch(50, 0, 2, 50)})};
  Document doc;
  add_checks_section(doc, reproduction_checks(runs, paper()));
  add_headline_section(doc, runs, paper());
  const std::string md = doc.markdown();
  EXPECT_NE(
      md.find("| reference | improved_tsk | track_10 on the estimate | RMSE ≤ 0.2049°, OS ≤ "
              "2.9 %, SE ≤ 0.415°, max\\|e\\| ≤ 0.6° | RMSE 0.3, OS 1, SE 0.1, max\\|e\\| 0.5 "
              "| **not met**: RMSE ≤ 0.2049° |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| converged 48/50: stop contacts 0; estimate within 50/50; true within 48/50 "
                    "| **not met**: trials with true \\|e\\| < 1° over the last 1 s = 50 |"),
            std::string::npos)
      << md;
  // Headline: estimate (paper) / true, linked to the experiment's section.
  EXPECT_NE(md.find("| reference | improved_tsk | "
                    "[track_10](#track_10--improved_tsk-on-the-reference-bench) | "
                    "0.3000 (0.2049) / 9.0000 |"),
            std::string::npos)
      << md;
  EXPECT_EQ(anchor_of(experiment_heading(runs[0].place, "track_10")),
            "track_10--improved_tsk-on-the-reference-bench");
}

}  // namespace
}  // namespace bicopter
