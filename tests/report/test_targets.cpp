// Pass/miss against the project's targets, on synthetic metrics and traces whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bicopter/report/targets.hpp"

namespace {

using bicopter::Targets;

sim::Metrics tracking(double rmse, double os, double se, double max_e) {
  sim::Metrics m;
  m.rmse_deg = rmse;
  m.overshoot_pct = os;
  m.steady_state_error_deg = se;
  m.max_abs_error_deg = max_e;
  return m;
}

TEST(Targets, TrackingPassesAtTheLimitsAndMissesJustBeyondEach) {
  const Targets t;
  EXPECT_TRUE(bicopter::check_tracking(tracking(0.2049, 2.9, 0.415, 0.86), t).pass());
  const bicopter::Verdict rmse = bicopter::check_tracking(tracking(0.2050, 2.9, 0.415, 0.86), t);
  EXPECT_FALSE(rmse.pass());
  EXPECT_FALSE(rmse.checks[0].pass);
  EXPECT_TRUE(rmse.checks[1].pass);
  EXPECT_EQ(rmse.summary(), "miss: RMSE ≤ 0.2049°");
  EXPECT_FALSE(bicopter::check_tracking(tracking(0.1, 2.91, 0.1, 0.1), t).checks[1].pass);
  EXPECT_FALSE(bicopter::check_tracking(tracking(0.1, 1.0, 0.416, 0.1), t).checks[2].pass);
  const bicopter::Verdict max_e = bicopter::check_tracking(tracking(0.1, 1.0, 0.1, 0.87), t);
  EXPECT_FALSE(max_e.checks[3].pass);
  EXPECT_EQ(max_e.summary(), "miss: max|e| ≤ 0.86°");
}

TEST(Targets, AMissingMetricIsAMissNotAPass) {
  sim::Metrics m = tracking(0.1, 1.0, 0.1, 0.1);
  m.overshoot_pct = std::nan("");  // undefined (null in metrics.json)
  const bicopter::Verdict v = bicopter::check_tracking(m, Targets{});
  EXPECT_FALSE(v.pass());
  EXPECT_FALSE(v.checks[1].pass);
  EXPECT_TRUE(std::isnan(v.checks[1].value));
  EXPECT_FALSE(bicopter::Verdict{}.pass());  // no checks: never a pass
}

TEST(Targets, TargetsComeFromTheStructNotConstants) {
  Targets strict;
  strict.tracking_rmse_deg = 0.05;
  EXPECT_FALSE(bicopter::check_tracking(tracking(0.1, 1.0, 0.1, 0.1), strict).pass());
  EXPECT_TRUE(bicopter::check_tracking(tracking(0.1, 1.0, 0.1, 0.1), Targets{}).pass());
}

TEST(Targets, ForcedRotorEventsFollowPeriodCountAndEnd) {
  sim::DisturbanceSpec d;
  d.forced_rotors.push_back({4.0, 8.0, 0.5, 0, 90.0, 10.0, false});
  const auto every = bicopter::disturbance_events(d, 36.0);
  ASSERT_EQ(every.size(), 4u);  // 4, 12, 20, 28
  EXPECT_DOUBLE_EQ(every[3].start_s, 28.0);
  EXPECT_DOUBLE_EQ(every[3].end_s, 28.5);
  d.forced_rotors[0].count = 2;
  EXPECT_EQ(bicopter::disturbance_events(d, 36.0).size(), 2u);
}

// A 20 s hold of 10° with disturbances at 5 s and 12 s (0.5 s long): the bar is knocked by
// `kick` degrees and, unless `stays_off`, is back after 1 s.
sim::Trace held(double kick, bool stays_off) {
  sim::Trace t;
  for (int k = 0; k <= 1000; ++k) {
    const double s = k * 0.02;
    double theta = 10.0;
    for (double start : {5.0, 12.0}) {
      if (s >= start && s < start + 1.5) theta = 10.0 + kick;
    }
    if (stays_off && s >= 12.0) theta = 10.0 + kick;
    t.t_s.push_back(s);
    t.reference_deg.push_back(10.0);
    t.theta_deg.push_back(theta);
  }
  return t;
}

TEST(Targets, RobustnessChecksDeviationAndReturnAfterEveryEvent) {
  const Targets t;
  const std::vector<bicopter::Event> events = {{5.0, 5.5}, {12.0, 12.5}};
  const bicopter::Verdict ok = bicopter::check_robustness(held(3.0, false), events, t);
  EXPECT_TRUE(ok.pass()) << ok.summary();
  EXPECT_DOUBLE_EQ(ok.checks[0].value, 3.0);
  EXPECT_DOUBLE_EQ(ok.checks[1].value, 2.0);

  const bicopter::Verdict big = bicopter::check_robustness(held(3.9, false), events, t);
  EXPECT_FALSE(big.checks[0].pass);
  EXPECT_TRUE(big.checks[1].pass);

  const bicopter::Verdict stuck = bicopter::check_robustness(held(3.0, true), events, t);
  EXPECT_TRUE(stuck.checks[0].pass);
  EXPECT_FALSE(stuck.checks[1].pass);
  EXPECT_DOUBLE_EQ(stuck.checks[1].value, 1.0);  // back after the first only

  EXPECT_FALSE(bicopter::check_robustness(held(0.0, false), {}, t).pass());  // nothing to judge
}

// A trial's last 3 s at 50 Hz holding 0°: a constant offset plus a sine of amplitude `swing`
// (period 0.5 s) that crosses zero at the last sample, through compute_metrics with the
// batches' 1 s steady window.
sim::Metrics ending(double offset_deg, double swing_deg, double max_angle_deg = 20.0) {
  constexpr double kTs = 0.02, kPi = 3.14159265358979323846;
  std::vector<double> t, r, y;
  for (int k = 0; k <= 150; ++k) {
    t.push_back(k * kTs);
    r.push_back(0.0);
    y.push_back(offset_deg + swing_deg * std::sin(2.0 * kPi * (150 - k) * kTs / 0.5));
  }
  sim::MetricsWindow w;
  w.sample_period_s = kTs;
  w.steady_window_s = 1.0;
  sim::Metrics m = sim::compute_metrics(t, r, y, w);
  m.max_abs_angle_deg = max_angle_deg;
  return m;
}

TEST(Targets, MonteCarloConvergenceJudgesTheWholeSteadyWindowOnBothSignals) {
  struct Case {
    const char* what;
    sim::Metrics truth, estimate;
    int contacts, true_misses, estimate_misses;
  };
  const sim::Metrics settled = ending(0.3, 0.1);
  const sim::Metrics cycle = ending(0.0, 1.5);  // 3° p-p, |e| = 0 at the last sample
  sim::Metrics undefined = settled;
  undefined.final_max_abs_error_deg = std::nan("");  // a miss, never a pass
  const Case cases[] = {
      {"settled", settled, settled, 0, 0, 0},
      {"limit cycle through zero at the end", cycle, cycle, 0, 1, 1},
      {"cycle on the true angle only", cycle, settled, 0, 1, 0},
      {"cycle on the estimate only", settled, cycle, 0, 0, 1},
      {"steady offset of 1°", ending(1.0, 0.0), settled, 0, 1, 0},
      {"at the stop", ending(0.3, 0.1, 45.0), settled, 1, 0, 0},
      {"undefined", undefined, settled, 0, 1, 0},
  };
  for (const Case& c : cases) {
    const bicopter::StabilityCount n =
        bicopter::count_converged({c.truth}, {c.estimate}, {45.0}, 1.0, Targets{});
    EXPECT_EQ(n.trials, 1) << c.what;
    EXPECT_EQ(n.stop_contacts, c.contacts) << c.what;
    EXPECT_EQ(n.true_misses, c.true_misses) << c.what;
    EXPECT_EQ(n.estimate_misses, c.estimate_misses) << c.what;
    const bool converged = c.contacts + c.true_misses + c.estimate_misses == 0;
    EXPECT_EQ(n.converged, converged ? 1 : 0) << c.what;
    EXPECT_EQ(bicopter::check_monte_carlo(n).pass(), converged) << c.what;
  }
  // The last sample alone would have passed the cycle: that is what the window is for.
  EXPECT_LT(cycle.final_abs_error_deg, 1e-9);
}

TEST(Targets, MonteCarloVerdictIsTheShareOfConvergedTrials) {
  const sim::Metrics settled = ending(0.3, 0.1), cycle = ending(0.0, 1.5);
  const std::vector<sim::Metrics> truth = {settled, cycle, settled, settled};
  const bicopter::StabilityCount c =
      bicopter::count_converged(truth, truth, std::vector<double>(4, 45.0), 1.0, Targets{});
  EXPECT_EQ(c.converged, 3);
  EXPECT_DOUBLE_EQ(c.window_s, 1.0);
  const bicopter::Verdict v = bicopter::check_monte_carlo(c);
  EXPECT_FALSE(v.pass());
  EXPECT_DOUBLE_EQ(v.checks[0].value, 75.0);
  EXPECT_EQ(v.checks[0].criterion, "100 % of trials converged");
}

}  // namespace
