// The paper's figures as the inference splits them, and how a residual and its tolerance read.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "infer/figures.hpp"
#include "problem.hpp"

namespace {

using infer::Figure;
using infer::Role;

std::set<std::string> experiments(const std::vector<Figure>& figures, Role role) {
  std::set<std::string> s;
  for (const Figure& f : figures)
    if (f.role == role) s.insert(f.experiment);
  return s;
}

TEST(InferFigures, SplitThePaperAsTheMethodStates) {
  const bicopter::PaperResults paper = bicopter::load_paper_results(repository_options().targets);
  const std::vector<Figure> additive = infer::paper_figures(paper, infer::ForcedReading::Additive);
  EXPECT_EQ(
      experiments(additive, Role::Calibration),
      (std::set<std::string>{"track_10", "track_15", "track_20", "robust_rotor1_high_additive"}));
  EXPECT_EQ(experiments(additive, Role::Validation),
            (std::set<std::string>{"track_12", "track_17", "step_10", "robust_rotor2_high_additive",
                                   "robust_alternating_additive", "mc_step_10"}));
  EXPECT_EQ(
      experiments(additive, Role::Shown),
      (std::set<std::string>{"robust_rotor1_high", "robust_rotor2_high", "robust_alternating"}));
  const std::vector<Figure> override_ = infer::paper_figures(paper, infer::ForcedReading::Override);
  EXPECT_EQ(experiments(override_, Role::Calibration).count("robust_rotor1_high"), 1u);
  int calibration = 0;
  for (const Figure& f : additive) {
    calibration += f.role == Role::Calibration ? 1 : 0;
    // The tracking cases' 1.7 s is t_f, not a settling time: never a figure.
    EXPECT_FALSE(f.experiment.rfind("track_", 0) == 0 && f.metric == "settling_time_s");
    if (f.experiment == "step_10" && f.metric == "settling_time_s") {
      EXPECT_TRUE(f.upper_bound);
      EXPECT_EQ(f.simulated, "settling_time_5pct_s");
      EXPECT_EQ(f.target, 1.5);
    }
    if (f.experiment == "mc_step_10") {
      EXPECT_EQ(f.target_spread, 0.055);
    }
  }
  EXPECT_EQ(calibration, 15);  // 5 + 4 + 5 tracking figures and the forced run's deviation
}

TEST(InferFigures, ResidualsAreRelativeAndBoundsCountOnlyTheirExcess) {
  Figure f;
  f.target = 0.4;
  f.got = 0.5;
  EXPECT_NEAR(f.residual(), 0.25, 1e-12);
  EXPECT_NEAR(f.tolerance(), 0.10, 1e-12);
  EXPECT_FALSE(f.within());
  f.role = Role::Validation;
  EXPECT_NEAR(f.tolerance(), 0.20, 1e-12);
  f.got = 0.33;
  EXPECT_TRUE(f.within());
  f.target_spread = 0.2;  // the paper's spread, when wider, is the tolerance
  f.got = 0.59;
  EXPECT_NEAR(f.tolerance(), 0.5, 1e-12);
  EXPECT_TRUE(f.within());
  f.upper_bound = true;
  f.got = 0.1;
  EXPECT_EQ(f.residual(), 0.0);
  f.got = std::numeric_limits<double>::quiet_NaN();  // never settled
  EXPECT_EQ(f.residual(), 10.0);
  EXPECT_FALSE(f.within());
}

}  // namespace
