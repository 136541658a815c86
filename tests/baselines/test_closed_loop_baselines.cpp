// Each linear baseline with its default parameters on the default plant (simulation): the paper's
// −10→10° and −20→20° tracking cases without touching the hard stops, settling within 1°.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/loop.hpp"
#include "sim/scenario.hpp"

namespace {

struct Case {
  const char* kind;
  const char* scenario;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.kind << " on " << c.scenario; }

class Baseline : public testing::TestWithParam<Case> {};

TEST_P(Baseline, TracksWithoutHardStopContact) {
  const Case c = GetParam();
  const sim::Scenario s =
      sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/scenarios/" + c.scenario,
                         {std::string("controller.kind=\"") + c.kind + "\""});
  auto controller = sim::make_controller(s);
  EXPECT_STREQ(controller->name(), c.kind);
  const sim::TrialResult r = sim::run_trial(s.config, *controller);
  const double stop_deg = s.config.plant.stop_angle_rad * 180.0 / 3.141592653589793;
  double max_abs_theta = 0.0;
  for (double theta : r.trace.theta_deg) max_abs_theta = std::max(max_abs_theta, std::fabs(theta));
  EXPECT_LT(max_abs_theta, stop_deg);
  const std::size_t last = r.trace.size() - 1;
  EXPECT_LT(std::fabs(r.trace.reference_deg[last] - r.trace.theta_deg[last]), 1.0);
  EXPECT_LT(r.truth.steady_state_error_deg, 1.0);
  EXPECT_LT(r.estimate.steady_state_error_deg, 0.2);
  // In the paper's ballpark, not merely stable: the move's overshoot and the estimate's RMSE.
  EXPECT_LT(r.estimate.overshoot_pct, 5.0);
  EXPECT_LT(r.estimate.rmse_deg, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Defaults, Baseline,
                         testing::Values(Case{"pid", "track_10.toml"}, Case{"pid", "track_20.toml"},
                                         Case{"lqr", "track_10.toml"}, Case{"lqr", "track_20.toml"},
                                         Case{"state_feedback", "track_10.toml"},
                                         Case{"state_feedback", "track_20.toml"}),
                         [](const testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.kind) + "_" +
                                  std::string(i.param.scenario).substr(0, 8);
                         });

}  // namespace
