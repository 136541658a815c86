// Every metric against values computed by hand (docs/plant.md §8 definitions).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/metrics.hpp"

namespace {

// A step 0 → 1 at t0 = 0.2 s sampled every 0.1 s:
//   y = 0 0 0 0.5 1.2 1.04 0.985 1.01 1 1,  e = r − y = 0 0 1 0.5 −0.2 −0.04 0.015 −0.01 0 0
struct StepCase {
  std::vector<double> t{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  std::vector<double> r{0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  std::vector<double> y{0, 0, 0, 0.5, 1.2, 1.04, 0.985, 1.01, 1.0, 1.0};
  sim::MetricsWindow w;
  StepCase() {
    w.sample_period_s = 0.1;
    w.eval_start_s = 0.0;
    w.move_start_s = 0.2;
    w.move_from_deg = 0.0;
    w.move_to_deg = 1.0;
    w.steady_window_s = 0.3;  // the last three samples
  }
  sim::Metrics metrics() const { return sim::compute_metrics(t, r, y, w); }
};

TEST(Metrics, ErrorIntegrals) {
  const sim::Metrics m = StepCase().metrics();
  EXPECT_NEAR(m.rmse_deg, std::sqrt(1.291925 / 10.0),
              1e-12);  // Σe² = 1 + .25 + .04 + .0016 + .000225 + .0001
  EXPECT_NEAR(m.iae_deg_s, 1.765 * 0.1, 1e-12);
  EXPECT_NEAR(m.ise_deg2_s, 1.291925 * 0.1, 1e-12);
  EXPECT_NEAR(m.itae_deg_s2,
              (0.2 * 1 + 0.3 * 0.5 + 0.4 * 0.2 + 0.5 * 0.04 + 0.6 * 0.015 + 0.7 * 0.01) * 0.1,
              1e-12);
  EXPECT_DOUBLE_EQ(m.max_abs_error_deg, 1.0);
}

TEST(Metrics, SteadyStateErrorUsesTheLastWindow) {
  const sim::Metrics m = StepCase().metrics();
  EXPECT_NEAR(m.steady_state_error_signed_deg, 1.0 - (1.01 + 1.0 + 1.0) / 3.0, 1e-12);
  EXPECT_NEAR(m.steady_state_error_deg, 0.01 / 3.0, 1e-12);
}

TEST(Metrics, OvershootIsRelativeToTheFinalReference) {
  EXPECT_NEAR(StepCase().metrics().overshoot_pct, 20.0, 1e-9);
  StepCase down;  // mirrored move 0 → −1: overshoot counts below the target
  for (double& v : down.r) v = -v;
  for (double& v : down.y) v = -v;
  down.w.move_to_deg = -1.0;
  EXPECT_NEAR(down.metrics().overshoot_pct, 20.0, 1e-9);
}

TEST(Metrics, SettlingTimesFromTheMoveStart) {
  const sim::Metrics m = StepCase().metrics();
  EXPECT_NEAR(m.settling_time_2pct_s, 0.4, 1e-12);  // last |y − 1| > 0.02 at t = 0.5
  EXPECT_NEAR(m.settling_time_5pct_s, 0.3, 1e-12);  // last |y − 1| > 0.05 at t = 0.4
}

TEST(Metrics, SettlingIsNaNWhenTheLastSampleIsOutsideTheBand) {
  StepCase c;
  c.y.back() = 1.1;
  EXPECT_TRUE(std::isnan(c.metrics().settling_time_2pct_s));
}

TEST(Metrics, SettlingIsZeroWhenNeverOutsideTheBand) {
  StepCase c;
  c.y = {0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  EXPECT_DOUBLE_EQ(c.metrics().settling_time_2pct_s, 0.0);
}

TEST(Metrics, RiseTimeTenToNinetyPercent) {
  EXPECT_NEAR(StepCase().metrics().rise_time_s, 0.1, 1e-12);  // 10 % at t = 0.3, 90 % at t = 0.4
}

TEST(Metrics, MoveMetricsAreNaNWithoutAMove) {
  StepCase c;
  c.w.move_to_deg = c.w.move_from_deg;
  const sim::Metrics m = c.metrics();
  EXPECT_TRUE(std::isnan(m.overshoot_pct));
  EXPECT_TRUE(std::isnan(m.settling_time_2pct_s));
  EXPECT_TRUE(std::isnan(m.rise_time_s));
  EXPECT_FALSE(std::isnan(m.rmse_deg));
}

TEST(Metrics, EvaluationWindowStartShiftsTheIntegrals) {
  StepCase c;
  c.w.eval_start_s = 0.3;  // samples from t = 0.3: e = 0.5 −0.2 −0.04 0.015 −0.01 0 0
  const sim::Metrics m = c.metrics();
  EXPECT_NEAR(m.iae_deg_s, 0.765 * 0.1, 1e-12);
  EXPECT_NEAR(m.itae_deg_s2, (0.1 * 0.2 + 0.2 * 0.04 + 0.3 * 0.015 + 0.4 * 0.01) * 0.1, 1e-12);
  EXPECT_NEAR(m.max_abs_error_deg, 0.5, 1e-12);
}

TEST(Metrics, FinalWindowMaxAndSwingOverTheSteadyWindow) {
  StepCase c;  // last three samples: e = −0.01 0 0
  sim::Metrics m = c.metrics();
  EXPECT_NEAR(m.final_max_abs_error_deg, 0.01, 1e-12);
  EXPECT_NEAR(m.final_peak_to_peak_deg, 0.01, 1e-12);
  // A swing through zero at the last sample: the last sample says 0, the window 0.8 and 1.3.
  c.y = {0, 0, 0, 0.5, 1.2, 1.04, 0.985, 1.5, 0.2, 1.0};  // e = … −0.5 0.8 0
  m = c.metrics();
  EXPECT_DOUBLE_EQ(m.final_abs_error_deg, 0.0);
  EXPECT_NEAR(m.final_max_abs_error_deg, 0.8, 1e-12);
  EXPECT_NEAR(m.final_peak_to_peak_deg, 1.3, 1e-12);
  c.w.steady_window_s = 0.1;  // the last sample alone
  EXPECT_DOUBLE_EQ(c.metrics().final_max_abs_error_deg, 0.0);
  EXPECT_TRUE(std::isnan(sim::compute_metrics({}, {}, {}, c.w).final_max_abs_error_deg));
}

}  // namespace
