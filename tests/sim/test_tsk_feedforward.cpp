// The TSK's reference feedforward drawn from the design model (sim/tsk_feedforward.hpp): the
// inverse's weights on hand-worked plants, the scenario's scales reaching the controller that
// flies (fixed and adaptive TSK), and in closed loop the lag during a move gone.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/adaptive_tsk_controller.hpp"
#include "sim/linear_design.hpp"
#include "sim/loop.hpp"
#include "sim/scenario.hpp"
#include "sim/tsk_controller.hpp"
#include "sim/tsk_feedforward.hpp"

namespace sim {
namespace {

const std::string kRoot = BICOPTER_SOURCE_DIR;

// w = (s/G)·(π/180)·(k, b + τk, J + τb), s = 50/authority % per µs; values worked by hand.
TEST(TskFeedforward, InvertsTheDesignModel) {
  struct Case {
    const char* name;
    double j, k, b, g, tau;
    bool lag;
    double authority_us;
    double w[3];
  };
  const Case cases[] = {
      {"no lag",
       0.01,
       0.05,
       0.02,
       0.002,
       0.05,
       false,
       50.0,
       {0.436332313, 0.174532925, 0.0872664626}},
      {"lag", 0.01, 0.05, 0.02, 0.002, 0.05, true, 50.0, {0.436332313, 0.196349541, 0.0959931089}},
      {"tipping bar, wide authority",
       0.005,
       -0.01,
       0.13,
       0.003,
       0.025,
       true,
       137.8,
       {-0.0211094491, 0.273895102, 0.0174152955}},
  };
  for (const Case& c : cases) {
    const DesignPlant p{c.j, c.k, c.b, c.g, c.tau, c.lag};
    CommandMapping m;
    m.authority_us = c.authority_us;
    double w[3];
    inverse_feedforward(p, m, w);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(w[i], c.w[i], 1e-9) << c.name << ", weight " << i;
  }
}

Scenario scenario(const std::string& profile, const std::vector<std::string>& overrides) {
  return load_scenario(kRoot + "/scenarios/track_20.toml", overrides,
                       {kRoot + "/controllers/" + profile}, kRoot + "/benches/paper_rig.toml");
}

const std::vector<std::string> kScales = {"controller.tsk.feedforward_stiffness_scale=0.5",
                                          "controller.tsk.feedforward_damping_scale=1",
                                          "controller.tsk.feedforward_inertia_scale=2"};

// The bench's nominal design model at the mapping's base pulses, scaled term by term, in the
// law the scenario flies; the adaptive TSK's fixed law carries the same weights. Both shipped
// profiles fly the inverse itself (scales 1); with the keys at 0 every weight is 0.
TEST(TskFeedforward, TheScenarioFliesTheScaledInverse) {
  const std::vector<std::string> kOff = {"controller.tsk.feedforward_stiffness_scale=0",
                                         "controller.tsk.feedforward_damping_scale=0",
                                         "controller.tsk.feedforward_inertia_scale=0"};
  struct Case {
    const std::vector<std::string>* overrides;
    double scale[3];
  };
  const std::vector<std::string> kShipped;
  const Case cases[] = {
      {&kScales, {0.5, 1.0, 2.0}}, {&kShipped, {1.0, 1.0, 1.0}}, {&kOff, {0, 0, 0}}};
  for (const char* profile : {"improved_tsk.toml", "adaptive_tsk.toml"}) {
    for (const Case& k : cases) {
      const Scenario s = scenario(profile, *k.overrides);
      const double hover[2] = {50.0, 50.0};
      const SimConfig& c = s.config;
      double inverse[3];
      inverse_feedforward(
          resolve_design_plant(c.controller.design, c.plant, c.rotor, c.mapping, hover), c.mapping,
          inverse);
      const std::unique_ptr<Controller> controller = make_controller(s);
      const auto* tsk = dynamic_cast<const TskController*>(controller.get());
      const auto* adaptive = dynamic_cast<const AdaptiveTskController*>(controller.get());
      ASSERT_TRUE(tsk != nullptr || adaptive != nullptr) << profile;
      const double* w =
          tsk != nullptr ? tsk->settings().feedforward : adaptive->settings().feedforward;
      for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(w[i], k.scale[i] * inverse[i]) << profile << ", weight " << i;
        EXPECT_EQ(w[i] != 0.0, k.scale[i] != 0.0) << profile << ", weight " << i;
      }
    }
  }
}

// -20 → 20° in 1.7 s on the reference bench with the improved TSK's designed terms: the
// feedback alone (the feedforward's keys at 0) lags the move by 1.6°; with the design model's
// inverse, as the profile ships, the lag is gone to under half of that (0.64° on this build).
TEST(TskFeedforward, TheInverseRemovesTheLagDuringTheMove) {
  auto max_error = [](const std::vector<std::string>& overrides) {
    const Scenario s = load_scenario(kRoot + "/scenarios/track_20.toml", overrides,
                                     {kRoot + "/controllers/improved_tsk.toml"});
    const std::unique_ptr<Controller> c = make_controller(s);
    TrialResult r;
    run_trial(s.config, *c, Recording::MetricsOnly, r);
    return r.estimate.max_abs_error_deg;
  };
  const double without = max_error({"controller.tsk.feedforward_stiffness_scale=0",
                                    "controller.tsk.feedforward_damping_scale=0",
                                    "controller.tsk.feedforward_inertia_scale=0"});
  const double with = max_error({});
  EXPECT_GT(without, 1.2);
  EXPECT_LT(with, 0.5 * without);
}

}  // namespace
}  // namespace sim
