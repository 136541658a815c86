// The adaptive TSK in closed loop: bounded over the nominal Monte Carlo trials, and its figures
// against the fixed TSK on the drifted benches (benches/drift/*.toml, docs/adaptive.md).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "sim/adaptive_tsk_controller.hpp"
#include "sim/loop.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"

namespace sim {
namespace {

const std::string kRoot = BICOPTER_SOURCE_DIR;

// The reference regressor off: the adaptation on e alone (docs/adaptive.md, "Results").
const std::vector<std::string> kRegressorOff = {"controller.adaptive.ff_angle_gain=0",
                                                "controller.adaptive.ff_rate_gain=0",
                                                "controller.adaptive.ff_accel_gain=0"};

Scenario scenario(const std::string& name, const std::string& profile,
                  const std::string& bench = "", const std::vector<std::string>& overrides = {}) {
  return load_scenario(kRoot + "/scenarios/" + name + ".toml", overrides,
                       {kRoot + "/controllers/" + profile},
                       bench.empty() ? "" : kRoot + "/" + bench);
}

// mc_track_10's 50 randomised trials (docs/plant.md §10 ranges), with the shipped settings and
// with the reference regressor off: in every trial each consequent and each feedforward weight
// ends inside its box, the errors stay finite and the adaptive law tracks within 20 % (+0.05°)
// of the fixed TSK on the same trial — no divergence, no drift.
class NominalMonteCarlo : public ::testing::TestWithParam<bool> {};

TEST_P(NominalMonteCarlo, TheAdaptiveTskStaysBounded) {
  const Scenario adaptive = scenario("mc_track_10", "adaptive_tsk.toml", "",
                                     GetParam() ? std::vector<std::string>{} : kRegressorOff);
  const Scenario fixed = scenario("mc_track_10", "improved_tsk.toml");
  ASSERT_EQ(adaptive.config.controller.kind, ControllerKind::AdaptiveTsk);
  ASSERT_TRUE(adaptive.config.montecarlo.randomise);
  const std::unique_ptr<Controller> a = make_controller(adaptive);
  const std::unique_ptr<Controller> f = make_controller(fixed);
  const auto& law = dynamic_cast<const AdaptiveTskController&>(*a);
  const AdaptiveParams& box = adaptive.config.controller.adaptive;
  TrialResult ra, rf;
  int adapted = 0;
  ASSERT_EQ(adaptive.config.montecarlo.trials, 50);
  for (int i = 0; i < adaptive.config.montecarlo.trials; ++i) {
    const SimConfig c = trial_config(adaptive.config, i);
    run_trial(c, *a, Recording::MetricsOnly, ra);
    run_trial(trial_config(fixed.config, i), *f, Recording::MetricsOnly, rf);
    bool moved = false;
    for (const double t : law.adaptation().consequents()) {
      ASSERT_TRUE(t >= box.lo_pct && t <= box.hi_pct) << "trial " << i << ": " << t;
      moved = moved || t != 0.0;
    }
    const double bound[3] = {30.0, 60.0, 100.0};  // φ's bounds: the projection is box / bound
    for (int k = 0; k < 3; ++k) {
      const double w = law.adaptation().feedforward()[k];
      ASSERT_TRUE(w >= box.lo_pct / bound[k] && w <= box.hi_pct / bound[k]) << i << ": " << w;
      ASSERT_TRUE(GetParam() || w == 0.0) << "off unless its gains are set";
    }
    adapted += moved;
    ASSERT_TRUE(std::isfinite(ra.estimate.rmse_deg)) << i;
    EXPECT_LE(ra.estimate.max_abs_error_deg, 1.2 * rf.estimate.max_abs_error_deg + 0.05) << i;
    EXPECT_LE(ra.estimate.rmse_deg, 1.2 * rf.estimate.rmse_deg + 0.05) << i;
    EXPECT_LE(ra.truth.max_abs_error_deg, 1.2 * rf.truth.max_abs_error_deg + 0.05) << i;
  }
  EXPECT_GE(adapted, 40);  // the adaptation did run in (nearly) every trial
}

INSTANTIATE_TEST_SUITE_P(Settings, NominalMonteCarlo, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return i.param ? std::string("Shipped")
                                          : std::string("WithoutTheReferenceRegressor");
                         });

// The drifted benches, fixed against adaptive on the paper's five tracking cases (estimate
// RMSE and max error, what the paper could measure). The drift is real: the fixed TSK tracks
// worse on each than on the reference bench. The adaptive law beats the fixed one on average
// over the ten figures of each bench, and no figure is more than 10 % (+0.002°) worse
// (docs/adaptive.md, "The reference regressor": it does not win every figure; measured worst
// +7.8 %, drift_payload track_15 RMSE, the cost of learning inside the scored move).
class DriftedBench : public ::testing::TestWithParam<const char*> {};

TEST_P(DriftedBench, TheAdaptiveTskBeatsTheFixedOneOnAverage) {
  const auto figures = [](const char* track, const std::string& profile, const std::string& bench,
                          double* out) {
    const Scenario s = scenario(track, profile, bench);
    const std::unique_ptr<Controller> c = make_controller(s);
    const TrialResult r = run_trial(s.config, *c);
    out[0] = r.estimate.rmse_deg;
    out[1] = r.estimate.max_abs_error_deg;
  };
  double ratio_sum = 0.0;
  int count = 0;
  for (const char* track : {"track_10", "track_12", "track_15", "track_17", "track_20"}) {
    double fixed[2], adaptive[2], nominal[2];
    figures(track, "improved_tsk.toml", GetParam(), fixed);
    figures(track, "adaptive_tsk.toml", GetParam(), adaptive);
    figures(track, "improved_tsk.toml", "", nominal);
    EXPECT_GT(fixed[0], nominal[0]) << track << ": the bench does not drift";
    for (int m = 0; m < 2; ++m) {
      EXPECT_LE(adaptive[m], 1.10 * fixed[m] + 0.002) << track << ", figure " << m;
      ratio_sum += adaptive[m] / fixed[m];
      ++count;
    }
  }
  EXPECT_LT(ratio_sum / count, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Benches, DriftedBench,
                         ::testing::Values("benches/drift/payload.toml", "benches/drift/rotor.toml",
                                           "benches/drift/damping.toml"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           const std::string p = i.param;
                           const std::size_t name = p.rfind('/') + 1;
                           return p.substr(name, p.find(".toml") - name);
                         });

// The reference regressor in a session (five moves, the last one scored): the weights it
// learned on the earlier moves stay, so the trim over the operating point, the damping and the
// inertia are in the command when the scored move starts. On the weak rotor and the damped
// bench it cuts the estimate RMSE by at least 10 % and the max error by at least 20 % against
// the fixed TSK (measured: 19 % and 18 % RMSE, 39 % and 36 % max; docs/adaptive.md).
class DriftedSession : public ::testing::TestWithParam<const char*> {};

TEST_P(DriftedSession, TheReferenceRegressorBeatsTheFixedTskByAMargin) {
  const auto run = [](const std::string& profile, const std::vector<std::string>& overrides) {
    const Scenario s = scenario("session_track_10", profile, GetParam(), overrides);
    const std::unique_ptr<Controller> c = make_controller(s);
    return run_trial(s.config, *c).estimate;
  };
  const Metrics fixed = run("improved_tsk.toml", {});
  const Metrics adaptive = run("adaptive_tsk.toml", {});
  EXPECT_LE(adaptive.rmse_deg, 0.9 * fixed.rmse_deg);
  EXPECT_LE(adaptive.max_abs_error_deg, 0.8 * fixed.max_abs_error_deg);
}

INSTANTIATE_TEST_SUITE_P(Benches, DriftedSession,
                         ::testing::Values("benches/drift/rotor.toml",
                                           "benches/drift/damping.toml"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           const std::string p = i.param;
                           const std::size_t name = p.rfind('/') + 1;
                           return p.substr(name, p.find(".toml") - name);
                         });

struct BadAdaptation {
  const char* line;
  const char* error;
};

// Every adaptation key is range-checked at its place in the file, like the other laws' keys.
TEST(AdaptiveTskController, BadSettingsAreErrorsAtTheirPlace) {
  const BadAdaptation rows[] = {
      {"gain_pct_per_deg = -1",
       "s.toml:5:20: error: controller.adaptive.gain_pct_per_deg must be in [0, 1000] %/deg, got "
       "-1"},
      {"lambda_per_s = nan",
       "s.toml:5:16: error: controller.adaptive.lambda_per_s must be in [0, 1000] 1/s, got nan"},
      {"dead_zone_deg_s = -0.5",
       "s.toml:5:19: error: controller.adaptive.dead_zone_deg_s must be in [0, 10000] deg/s, got "
       "-0.5"},
      {"leakage_per_s = -1",
       "s.toml:5:17: error: controller.adaptive.leakage_per_s must be in [0, 1000] 1/s, got -1"},
      {"lo_pct = 1",
       "s.toml:5:10: error: controller.adaptive.lo_pct must be in [-100, 0] %, got 1"},
      {"hi_pct = -1",
       "s.toml:5:10: error: controller.adaptive.hi_pct must be in [0, 100] %, got -1"},
      {"filter_s = -1",
       "s.toml:5:12: error: controller.adaptive.filter_s must be in [0, 100] s, got -1"},
      {"ff_rate_gain = -1",
       "s.toml:5:16: error: controller.adaptive.ff_rate_gain must be in [0, 1000] %*s^2/deg^3, got "
       "-1"},
  };
  for (const BadAdaptation& r : rows) {
    const std::string text = "[controller]\nkind = \"adaptive_tsk\"\nmodel = \"" + kRoot +
                             "/models/paper_tsk.toml\"\n[controller.adaptive]\n" + r.line + "\n";
    std::string got;
    try {
      load_scenario_text(text, "s.toml");
    } catch (const bicopter::InputError& e) {
      got = e.diagnostics().front().format();
    }
    EXPECT_EQ(got, r.error) << r.line;
  }
}

}  // namespace
}  // namespace sim
