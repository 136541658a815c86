// The observer-based baselines' two-degree-of-freedom design in closed loop (simulation): with the
// reference feedforward of the design model's inverse (controller.<kind>.feedforward_*_scale = 1)
// the default LQR and pole placement follow the paper's −20→20° move with less lag than on
// feedback alone. Measured on the reference bench: IAE 3.39 → 2.24 °·s (state feedback), 3.76 →
// 2.16 (LQR); estimate RMSE 0.405 → 0.170°, 0.417 → 0.157°.
#include <gtest/gtest.h>

#include <string>

#include "sim/loop.hpp"
#include "sim/scenario.hpp"

namespace {

sim::TrialResult fly(const std::string& kind, double scale) {
  std::vector<std::string> keys = {"controller.kind=\"" + kind + "\""};
  for (const char* term : {"stiffness", "damping", "inertia"})
    keys.push_back("controller." + kind + ".feedforward_" + term +
                   "_scale=" + std::to_string(scale));
  const sim::Scenario s =
      sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/scenarios/track_20.toml", keys);
  auto controller = sim::make_controller(s);
  return sim::run_trial(s.config, *controller);
}

class TwoDof : public testing::TestWithParam<const char*> {};

TEST_P(TwoDof, TheFeedforwardCutsTheLagOfTheMove) {
  const sim::TrialResult feedback = fly(GetParam(), 0.0);
  const sim::TrialResult two_dof = fly(GetParam(), 1.0);
  EXPECT_LT(two_dof.truth.iae_deg_s, 0.75 * feedback.truth.iae_deg_s);
  EXPECT_LT(two_dof.estimate.rmse_deg, 0.5 * feedback.estimate.rmse_deg);
  EXPECT_LT(two_dof.truth.steady_state_error_deg, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Defaults, TwoDof, testing::Values("state_feedback", "lqr"));

}  // namespace
