// The two-input TSK's tuning keys (sim/tsk_tuning.hpp): the scaling gains make the model fly
// u(k_e·e, k_d·ė, s·∫e) exactly, clamped inputs included, and a term without points is refused.
#include <gtest/gtest.h>

#include <string>

#include "bicopter/interop/fll.hpp"
#include "sim/tsk2_controller.hpp"
#include "sim/tsk_tuning.hpp"

namespace {

namespace interop = bicopter::interop;

// A 3 × 2 grid: triangles and shoulders on e (locked to ±4), shoulders on de (locked to ±10),
// linear consequents in e, de and ie that differ from rule to rule.
const char* kGrid = R"(Engine: grid
InputVariable: e
  enabled: true
  range: -4.000 4.000
  lock-range: true
  term: N Trapezoid -inf -inf -2.000 0.000
  term: Z Triangle -2.000 0.000 2.000
  term: P Trapezoid 0.000 2.000 inf inf
InputVariable: de
  enabled: true
  range: -10.000 10.000
  lock-range: true
  term: N Trapezoid -inf -inf -5.000 5.000
  term: P Trapezoid -5.000 5.000 inf inf
InputVariable: ie
  enabled: true
  range: -20.000 20.000
OutputVariable: rotor1
  enabled: true
  range: 0.000 100.000
  default: 50.000
  term: NN Linear 2.000 0.500 1.000 40.000
  term: NP Linear 3.000 0.200 1.500 45.000
  term: ZN Linear 4.000 0.400 0.500 50.000
  term: ZP Linear 5.000 0.300 2.000 50.000
  term: PN Linear 1.000 0.600 1.000 55.000
  term: PP Linear 2.500 0.100 0.800 60.000
OutputVariable: rotor2
  enabled: true
  range: 0.000 100.000
  default: 50.000
  term: NN Linear -2.000 -0.500 -1.000 60.000
  term: NP Linear -3.000 -0.200 -1.500 55.000
  term: ZN Linear -4.000 -0.400 -0.500 50.000
  term: ZP Linear -5.000 -0.300 -2.000 50.000
  term: PN Linear -1.000 -0.600 -1.000 45.000
  term: PP Linear -2.500 -0.100 -0.800 40.000
RuleBlock: rules
  enabled: true
  conjunction: AlgebraicProduct
  activation: General
  rule: if e is N and de is N then rotor1 is NN and rotor2 is NN
  rule: if e is N and de is P then rotor1 is NP and rotor2 is NP
  rule: if e is Z and de is N then rotor1 is ZN and rotor2 is ZN
  rule: if e is Z and de is P then rotor1 is ZP and rotor2 is ZP
  rule: if e is P and de is N then rotor1 is PN and rotor2 is PN
  rule: if e is P and de is P then rotor1 is PP and rotor2 is PP
)";

interop::Model grid_model(const std::string& text = kGrid) {
  auto m = interop::read_fll(text, "grid.fll");
  EXPECT_TRUE(m) << m.error.message;
  return *m.value;
}

struct Output {
  double u[2];
};
Output evaluate(const sim::Tsk2Engine& engine, double e, double de, double ie) {
  const double in[3] = {e, de, ie};
  Output o{};
  EXPECT_EQ(engine.evaluate(in, o.u), tsk::Status::Ok);
  return o;
}

struct Gains {
  const char* name;
  sim::Tsk2Tuning tuning;
};

TEST(Tsk2Tuning, TheTunedModelReadsItsInputsThroughTheGains) {
  const Gains cases[] = {{"defaults", {}},
                         {"error gain", {2.5, 1.0, 1.0}},
                         {"rate gain", {1.0, 0.3, 1.0}},
                         {"integral scale", {1.0, 1.0, 0.4}},
                         {"all three", {0.6, 1.7, 3.0}}};
  // Inside the partitions, between peaks, and beyond the ranges of either model (clamped).
  const double points[][3] = {{0.0, 0.0, 0.0},  {0.7, -3.0, 2.0},   {-1.3, 4.0, -5.0},
                              {3.1, 8.0, 1.0},  {-9.0, -30.0, 7.0}, {12.0, 0.5, -3.0},
                              {0.2, 25.0, 15.0}};
  sim::Tsk2Engine original;
  sim::Issues issues;
  ASSERT_TRUE(sim::build_tsk2_engine(grid_model(), original, issues));
  for (const Gains& g : cases) {
    SCOPED_TRACE(g.name);
    const interop::Model tuned_model = sim::apply_tuning(grid_model(), g.tuning, issues);
    ASSERT_TRUE(issues.empty()) << issues.front().message;
    sim::Tsk2Engine tuned;
    ASSERT_TRUE(sim::build_tsk2_engine(tuned_model, tuned, issues));
    for (const auto& p : points) {
      const Output a = evaluate(tuned, p[0], p[1], p[2]);
      const Output b = evaluate(original, g.tuning.error_gain * p[0], g.tuning.rate_gain * p[1],
                                g.tuning.integral_scale * p[2]);
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(a.u[j], b.u[j], 1e-9) << "e " << p[0] << " de " << p[1] << " ie " << p[2];
    }
  }
}

TEST(Tsk2Tuning, RefusesTermsWithoutPointsAndBadGains) {
  std::string text = kGrid;
  const std::string from = "term: Z Triangle -2.000 0.000 2.000";
  text.replace(text.find(from), from.size(), "term: Z Gaussian 0.000 1.000");
  sim::Issues issues;
  sim::apply_tuning(grid_model(text), sim::Tsk2Tuning{2.0, 1.0, 1.0}, issues);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues.front().key, "controller.tsk2.error_gain");
  EXPECT_NE(issues.front().message.find("term 'Z' is not one"), std::string::npos);

  issues.clear();
  sim::validate(sim::Tsk2Tuning{0.0, 1.0, -1.0}, issues);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "controller.tsk2.error_gain");
  EXPECT_EQ(issues[1].key, "controller.tsk2.integral_scale");
}

}  // namespace
