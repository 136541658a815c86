// The best TSK's goals in `compare`: which run is the best TSK, and each goal's verdict and
// figures computed from the runs' metrics and the tuning ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

#include <string>
#include <vector>

#include "bicopter/report/goals_section.hpp"
#include "bicopter/report/suite.hpp"
#include "bicopter/report/tuning_ranking.hpp"

namespace {

struct Case {
  const char* id;
  double estimate_rmse_deg, effort_pct, overshoot_pct;
};

bicopter::SuiteRun run(const std::string& label, const std::string& kind,
                       const std::vector<Case>& cases) {
  bicopter::SuiteRun r;
  r.label = label;
  r.kind = kind;
  for (const Case& c : cases) {
    bicopter::ExperimentOutcome o;
    o.spec = bicopter::select_experiments({c.id}).front();
    o.result.estimate.rmse_deg = c.estimate_rmse_deg;
    o.result.truth.effort_variation_pct = c.effort_pct;
    o.result.truth.overshoot_pct = c.overshoot_pct;
    r.outcomes.push_back(o);
  }
  return r;
}

bicopter::TuningRank rank(std::size_t k, double cost) {
  bicopter::TuningRank t;
  t.rank = k;
  t.record.tuned = k != 0;
  t.record.tuned_cost = cost;
  return t;
}

TEST(Goals, JudgedFromTheRunsAgainstTheRankedBaselines) {
  const std::vector<bicopter::SuiteRun> runs = {
      run("pid", "pid",
          {{"step_10", 0, 2461, 19.5}, {"track_10", 0.346, 2193, 1}, {"track_12", 0.406, 2200, 1}}),
      run("hand_tsk", "tsk",
          {{"step_10", 0, 100, 1.0}, {"track_10", 0.1, 100, 0}, {"track_12", 0.1, 100, 0}}),
      run("state_feedback", "state_feedback",
          {{"step_10", 0, 1673, 54.7}, {"track_10", 0.158, 906, 1}, {"track_12", 0.169, 950, 1}}),
      run("pdc", "pdc_tsk",
          {{"step_10", 0, 1585, 23.8}, {"track_10", 0.159, 946, 1}, {"track_12", 0.160, 2300, 1}}),
  };
  const std::vector<bicopter::TuningRank> tunings = {rank(3, 33.07), rank(0, std::nan("")),
                                                     rank(2, 20.99), rank(1, 20.74)};
  const std::size_t best = bicopter::best_tsk(runs, tunings);
  ASSERT_EQ(best, 3u);  // the unranked TSK does not count, however good its figures
  const std::vector<bicopter::GoalCheck> goals = bicopter::check_goals(runs, tunings, best);
  const struct {
    const char* verdict;
    const char* figures;
  } want[] = {
      {"met", "20.74 vs 20.99 (state_feedback, the lowest baseline; -1.19 %)"},
      {"missed",
       "above in track_10 0.1590 vs 0.1580 ° (state_feedback); at or below in track_12 0.1600 vs "
       "0.1690 ° (state_feedback)"},
      {"missed",
       "step_10 1585 vs 2461 % (pid); above in track_12 2300 vs 2200 % (pid); at or below in "
       "track_10 946 vs 2193 % (pid)"},
      {"missed", "step_10 23.8 % vs the bound 5 % (lowest baseline: 19.5 %, pid)"},
  };
  ASSERT_EQ(goals.size(), std::size(want));
  for (std::size_t i = 0; i < goals.size(); ++i) {
    SCOPED_TRACE(goals[i].goal);
    EXPECT_EQ(goals[i].verdict, want[i].verdict);
    EXPECT_EQ(goals[i].figures, want[i].figures);
  }
}

TEST(Goals, NoneWithoutARankedTskAndNotJudgedWithoutBaselines) {
  const std::vector<bicopter::SuiteRun> runs = {run("pid", "pid", {{"step_10", 0, 1, 1}}),
                                                run("tsk", "tsk", {{"step_10", 0, 1, 1}})};
  EXPECT_EQ(bicopter::best_tsk(runs, {rank(1, 1.0), rank(0, std::nan(""))}), runs.size());
  const std::vector<bicopter::TuningRank> only_tsk = {rank(0, std::nan("")), rank(1, 1.0)};
  const std::vector<bicopter::GoalCheck> goals = bicopter::check_goals(runs, only_tsk, 1);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(goals[i].verdict, "not judged") << goals[i].goal;
  EXPECT_EQ(goals[3].verdict, "met");  // the bound needs no baseline
  EXPECT_EQ(goals[3].figures, "step_10 1.0 % vs the bound 5 %");
}

}  // namespace
