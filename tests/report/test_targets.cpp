// Pass/miss against the project's targets, on synthetic metrics and traces whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(Targets, MonteCarloStabilityCountsStopContactAndFinalError) {
  std::vector<sim::Metrics> m(4);
  m[0].max_abs_angle_deg = 20.0, m[0].final_abs_error_deg = 0.2;  // stable
  m[1].max_abs_angle_deg = 45.0, m[1].final_abs_error_deg = 0.2;  // at the stop
  m[2].max_abs_angle_deg = 20.0, m[2].final_abs_error_deg = 1.0;  // not within 1°
  m[3].max_abs_angle_deg = 20.0, m[3].final_abs_error_deg = std::nan("");
  const std::vector<double> stops(4, 45.0);
  const bicopter::StabilityCount c = bicopter::count_stable(m, stops, Targets{});
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.stable, 1);
  EXPECT_EQ(c.stop_contacts, 1);
  EXPECT_EQ(c.final_error_misses, 2);
  const bicopter::Verdict v = bicopter::check_monte_carlo(c);
  EXPECT_FALSE(v.pass());
  EXPECT_DOUBLE_EQ(v.checks[0].value, 25.0);
  const std::vector<sim::Metrics> good(3, m[0]);
  EXPECT_TRUE(bicopter::check_monte_carlo(
                  bicopter::count_stable(good, std::vector<double>(3, 45.0), Targets{}))
                  .pass());
}

}  // namespace
