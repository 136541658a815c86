// The two-input TSK in the simulator: the law's output against a hand computation on a
// 2 × 2 grid (bilinear blend of four planes, ė clamped, ∫e frozen while saturated), and the
// models and settings it refuses, with the key each refusal names.
#include <gtest/gtest.h>

#include <string>

#include "bicopter/interop/fll.hpp"
#include "control/units.hpp"
#include "sim/tsk2_controller.hpp"

namespace {

namespace interop = bicopter::interop;

// e: shoulders meeting between −1 and 1 (a partition); de likewise between −10 and 10 and
// locked there. Rule "e is N and de is N" gives rotor 1 = 40 + 2e + 0.5de + 1·ie, the others
// constants 45, 55, 60; rotor 2 is 100 − rotor 1's constant.
const char* kGrid = R"(Engine: grid
InputVariable: e
  enabled: true
  range: -5.000 5.000
  lock-range: true
  term: N Trapezoid -inf -inf -1.000 1.000
  term: P Trapezoid -1.000 1.000 inf inf
InputVariable: de
  enabled: true
  range: -10.000 10.000
  lock-range: true
  term: N Trapezoid -inf -inf -10.000 10.000
  term: P Trapezoid -10.000 10.000 inf inf
InputVariable: ie
  enabled: true
  range: -20.000 20.000
OutputVariable: rotor1
  enabled: true
  range: 0.000 100.000
  default: 50.000
  term: NN Linear 2.000 0.500 1.000 40.000
  term: NP Constant 45.000
  term: PN Constant 55.000
  term: PP Constant 60.000
OutputVariable: rotor2
  enabled: true
  range: 0.000 100.000
  default: 50.000
  term: NN Constant 60.000
  term: NP Constant 55.000
  term: PN Constant 45.000
  term: PP Constant 40.000
RuleBlock: rules
  enabled: true
  conjunction: AlgebraicProduct
  activation: General
  rule: if e is N and de is N then rotor1 is NN and rotor2 is NN
  rule: if e is N and de is P then rotor1 is NP and rotor2 is NP
  rule: if e is P and de is N then rotor1 is PN and rotor2 is PN
  rule: if e is P and de is P then rotor1 is PP and rotor2 is PP
)";

interop::Model grid_model() {
  auto m = interop::read_fll(kGrid, "grid.fll");
  EXPECT_TRUE(m) << m.error.message;
  return *m.value;
}

TEST(Tsk2Controller, BlendsTheFourPlanesAroundTheInputs) {
  sim::Issues issues;
  auto c = sim::Tsk2Controller::create(grid_model(), {}, issues);
  ASSERT_TRUE(c) << issues.front().message;
  const double ts = 0.02;
  // First sample: e = 0.5 deg (ė = 0 without a previous sample; ∫e = 0.5·0.02).
  sim::RotorCommand u = c->update(control::deg_to_rad(0.5), 0.0, ts);
  // Degrees: e is N 0.25, P 0.75; de is N 0.5, P 0.5.
  const double ie = 0.5 * ts;
  const double nn = 40.0 + 2.0 * 0.5 + 0.5 * 0.0 + ie;
  double expected = 0.25 * 0.5 * nn + 0.25 * 0.5 * 45.0 + 0.75 * 0.5 * 55.0 + 0.75 * 0.5 * 60.0;
  EXPECT_NEAR(u.duty_pct[0], expected, 1e-12);
  EXPECT_NEAR(u.duty_pct[1], 0.25 * 0.5 * 60 + 0.25 * 0.5 * 55 + 0.75 * 0.5 * 45 + 0.75 * 0.5 * 40,
              1e-12);
  // Second sample: e = −0.5 deg, so ė = −50 deg/s, clamped to −10 (de is N alone); e is N 0.75.
  u = c->update(control::deg_to_rad(-0.5), 0.0, ts);
  const double ie2 = ie - 0.5 * ts;
  expected = 0.75 * (40.0 + 2.0 * -0.5 + 0.5 * -10.0 + ie2) + 0.25 * 55.0;
  EXPECT_NEAR(u.duty_pct[0], expected, 1e-9);
  EXPECT_NEAR(c->status().error_rate_deg_s, -50.0, 1e-9);  // the signal itself is not clamped
  EXPECT_FALSE(c->status().fallback);
}

TEST(Tsk2Controller, SignalSettingsComeFromTheProfile) {
  sim::Issues issues;
  auto c = sim::Tsk2Controller::create(grid_model(), {0.05, 7.0, 2.0}, issues);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->settings().rate_filter_s, 0.05);
  EXPECT_EQ(c->settings().integral_limit_deg_s, 7.0);
  EXPECT_EQ(c->settings().integral_band_deg, 2.0);
  EXPECT_EQ(c->settings().fallback_pct[0], 50.0);
}

struct Refusal {
  const char* what;
  std::string from, to;  ///< replaced in kGrid ("" from: the settings below)
  sim::Tsk2Params params;
  const char* key;
  const char* message;
};

class Tsk2Refusals : public ::testing::TestWithParam<Refusal> {};

TEST_P(Tsk2Refusals, NameTheKeyAndTheReason) {
  const Refusal& r = GetParam();
  std::string text = kGrid;
  if (!r.from.empty()) text.replace(text.find(r.from), r.from.size(), r.to);
  auto m = interop::read_fll(text, "grid.fll");
  ASSERT_TRUE(m) << m.error.message;
  sim::Issues issues;
  EXPECT_EQ(sim::Tsk2Controller::create(*m.value, r.params, issues), nullptr);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().key, r.key);
  EXPECT_NE(issues.front().message.find(r.message), std::string::npos) << issues.front().message;
}

INSTANTIATE_TEST_SUITE_P(
    Table, Tsk2Refusals,
    ::testing::Values(Refusal{"a rule on e alone",
                              "rule: if e is N and de is P then",
                              "rule: if e is N then",
                              {},
                              "rule",
                              "rule 2: a two-input TSK rule reads \"if e is A and de is B\""},
                      Refusal{"premises in the other order",
                              "rule: if e is P and de is N then",
                              "rule: if de is N and e is P then",
                              {},
                              "rule",
                              "rule 3: a two-input TSK rule reads"},
                      Refusal{"a curved term",
                              "term: N Trapezoid -inf -inf -10.000 10.000",
                              "term: N Gaussian -10.000 5.000",
                              {},
                              "model",
                              "the terms of e and de must each be an ordered partition"},
                      Refusal{"a filter beyond 1 s",
                              "",
                              "",
                              {2.0, 20.0, 1e9},
                              "controller.tsk2.rate_filter_s",
                              "must be in [0, 1] s"},
                      Refusal{"a negative integral limit",
                              "",
                              "",
                              {0.0, -1.0, 1e9},
                              "controller.tsk2.integral_limit_deg_s",
                              "must be in"}),
    [](const ::testing::TestParamInfo<Refusal>& i) {
      std::string n = i.param.what;
      for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

}  // namespace
