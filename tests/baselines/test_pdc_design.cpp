// The TSK of local state-feedback laws (sim/pdc_controller.hpp): with one rule it flies exactly
// the state-feedback baseline, and its three rules schedule the gains over |e| from the near
// design to the far one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/loop.hpp"
#include "sim/pdc_controller.hpp"
#include "sim/scenario.hpp"

namespace {

const std::string kScenarios = std::string(BICOPTER_SOURCE_DIR) + "/scenarios/";

// The pole-placement keys of a design, under the state-feedback prefix and under the PDC's.
std::vector<std::string> poles(const std::string& prefix, const std::vector<std::string>& values) {
  const char* keys[] = {"natural_freq_rad_s", "damping", "lag_pole_rad_s", "integral_pole_rad_s",
                        "observer_natural_freq_rad_s"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out.push_back("controller." + prefix + "." + keys[i] + "=" + values[i]);
  return out;
}

struct Equivalence {
  const char* name;
  const char* scenario;
  std::vector<std::string> poles;  ///< empty: the simulator's defaults
  const char* rules;               ///< "1", or "3" with the far pair equal to the near one
};
void PrintTo(const Equivalence& c, std::ostream* os) { *os << c.name; }

class OneRule : public testing::TestWithParam<Equivalence> {};

// Same duties and angles sample by sample over a whole trial (noise, estimator, saturation).
TEST_P(OneRule, FliesTheStateFeedbackBaseline) {
  const Equivalence& c = GetParam();
  std::vector<std::string> sf = poles("state_feedback", c.poles);
  sf.push_back("controller.kind=\"state_feedback\"");
  std::vector<std::string> pdc = poles("pdc_tsk", c.poles);
  pdc.push_back("controller.kind=\"pdc_tsk\"");
  pdc.push_back(std::string("controller.pdc_tsk.rules=") + c.rules);
  const std::string nf = c.poles.empty() ? "10.0" : c.poles[0];
  const std::string zeta = c.poles.size() > 1 ? c.poles[1] : "0.8";
  pdc.push_back("controller.pdc_tsk.far_natural_freq_rad_s=" + nf);
  pdc.push_back("controller.pdc_tsk.far_damping=" + zeta);
  const sim::Scenario a = sim::load_scenario(kScenarios + c.scenario, sf);
  const sim::Scenario b = sim::load_scenario(kScenarios + c.scenario, pdc);
  auto baseline = sim::make_controller(a);
  auto fuzzy = sim::make_controller(b);
  ASSERT_STREQ(fuzzy->name(), "pdc_tsk");
  const sim::TrialResult ra = sim::run_trial(a.config, *baseline);
  const sim::TrialResult rb = sim::run_trial(b.config, *fuzzy);
  ASSERT_EQ(ra.trace.size(), rb.trace.size());
  for (std::size_t i = 0; i < ra.trace.size(); ++i) {
    for (int j = 0; j < 2; ++j) {
      ASSERT_NEAR(ra.trace.duty_pct[j][i], rb.trace.duty_pct[j][i], 1e-12) << "sample " << i;
    }
    ASSERT_NEAR(ra.trace.theta_deg[i], rb.trace.theta_deg[i], 1e-12) << "sample " << i;
  }
  EXPECT_NEAR(ra.estimate.rmse_deg, rb.estimate.rmse_deg, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Designs, OneRule,
    testing::Values(
        Equivalence{"defaults_track_10", "track_10.toml", {}, "1"},
        Equivalence{
            "stiff_track_20", "track_20.toml", {"50.0", "0.41", "100.0", "29.6", "27.4"}, "1"},
        Equivalence{
            "stiff_step_10", "step_10.toml", {"50.0", "0.41", "100.0", "29.6", "27.4"}, "1"},
        Equivalence{"three_equal_rules_track_10", "track_10.toml", {}, "3"}),
    [](const testing::TestParamInfo<Equivalence>& i) { return std::string(i.param.name); });

// The gains the engine gives at e: the near rule's inside the band, the far rules' beyond the
// blend, the straight line between (here halfway), and the same for −e.
TEST(PdcSchedule, BlendsNearAndFarGainsOverAbsError) {
  sim::PdcParams p;
  p.near.natural_freq_rad_s = 12.0;
  p.far_natural_freq_rad_s = 40.0;
  p.near_band_deg = 1.5;
  p.blend_deg = 3.0;
  const sim::Scenario s = sim::load_scenario(kScenarios + "track_10.toml");
  const sim::DesignPlant plant =
      sim::resolve_design_plant(s.config.controller.design, s.config.plant, s.config.rotor,
                                s.config.mapping, p.near.law.base_duty_pct);
  sim::Issues issues;
  auto c = sim::PdcController::create(p, plant, s.config.mapping, 0.02, issues);
  ASSERT_NE(c, nullptr);
  const sim::PdcDesign& d = c->design();
  const Eigen::RowVectorXd& near = d.near.gains.k;
  const Eigen::RowVectorXd& far = d.far.gains.k;
  ASSERT_EQ(near.size(), 4);
  ASSERT_GT(std::fabs(far(0) - near(0)), 1.0);  // the designs differ
  control::PdcEngine<double> engine;
  ASSERT_EQ(control::build_pdc(d.rules, engine), tsk::Status::Ok);
  struct Point {
    double e_deg, far_share;
  };
  const Point points[] = {{0.0, 0.0},  {1.5, 0.0}, {-1.5, 0.0}, {3.0, 0.5},
                          {-3.0, 0.5}, {4.5, 1.0}, {-4.5, 1.0}, {30.0, 1.0}};
  for (const Point& q : points) {
    double k[control::kPdcMaxGains] = {};
    ASSERT_EQ(engine.evaluate(q.e_deg, k), tsk::Status::Ok);
    for (Eigen::Index g = 0; g < near.size(); ++g) {
      const double expected = (1.0 - q.far_share) * near(g) + q.far_share * far(g);
      EXPECT_NEAR(k[g], expected, 1e-9 * std::fabs(expected)) << "e " << q.e_deg << " gain " << g;
    }
  }
}

TEST(PdcSchedule, RejectsARuleCountItCannotBuild) {
  struct Bad {
    const char* override;
    const char* key;
  };
  const Bad cases[] = {{"controller.pdc_tsk.rules=2", "controller.pdc_tsk.rules"},
                       {"controller.pdc_tsk.blend_deg=0.0", "controller.pdc_tsk.blend_deg"},
                       {"controller.pdc_tsk.far_damping=9.0", "controller.pdc_tsk.far_damping"}};
  for (const Bad& b : cases) {
    try {
      sim::load_scenario(kScenarios + "track_10.toml",
                         {"controller.kind=\"pdc_tsk\"", std::string(b.override)});
      ADD_FAILURE() << b.override << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
