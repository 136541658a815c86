// FLL reader and writer: structure, full-precision round trips, every supported option.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fll.hpp"
#include "support.hpp"

using namespace bicopter::interop;

namespace {

const char* kDemo = R"(# 1 input, 2 outputs, zero-order and first-order TS
Engine: bicopter_demo
InputVariable: error
  enabled: true
  range: -30.000 30.000
  lock-range: false
  term: NEG  Trapezoid -40.000 -30.000 -10.000 0.000
  term: ZERO Triangle  -10.000   0.000  10.000
  term: POS  Trapezoid   0.000  10.000  30.000 40.000
OutputVariable: u1
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: none                 # = sum; version-independent
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: LOW  Linear 0.005 0.300     # u = 0.005*error + 0.300
  term: MID  Linear 0.020 0.500
  term: HIGH Linear 0.005 0.700
OutputVariable: u2
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  lock-previous: false
  term: A Constant 0.7
  term: B Constant 0.5
  term: C Constant 0.3
RuleBlock: rules
  enabled: true
  conjunction: none
  disjunction: none
  implication: none
  activation: General
  rule: if error is NEG  then u1 is LOW  and u2 is A
  rule: if error is ZERO then u1 is MID  and u2 is B
  rule: if error is POS  then u1 is HIGH and u2 is C with 0.5
)";

Model read_ok(const std::string& text) {
  auto m = read_fll(text, "t.fll");
  EXPECT_TRUE(m) << m.error.format();
  return m ? *m.value : Model{};
}

}  // namespace

TEST(Fll, ReadsTheReferenceExampleStructure) {
  const Model m = read_ok(kDemo);
  EXPECT_EQ(m.name, "bicopter_demo");
  ASSERT_EQ(m.inputs.size(), 1u);
  ASSERT_EQ(m.outputs.size(), 2u);
  EXPECT_EQ(m.inputs[0].min, -30.0);
  EXPECT_EQ(m.inputs[0].terms.size(), 3u);
  EXPECT_EQ(m.inputs[0].terms[0].kind, TermKind::Trapezoid);
  EXPECT_EQ(m.inputs[0].terms[1].params, (std::vector<double>{-10, 0, 10}));
  EXPECT_EQ(m.outputs[0].terms[0].kind, TermKind::Linear);
  EXPECT_EQ(m.outputs[0].terms[0].params, (std::vector<double>{0.005, 0.3}));
  EXPECT_EQ(m.outputs[1].defuzzifier, Defuzzifier::WeightedSum);
  EXPECT_TRUE(std::isnan(m.outputs[0].default_value));
  ASSERT_EQ(m.blocks.size(), 1u);
  ASSERT_EQ(m.blocks[0].rules.size(), 3u);
  const Rule& r = m.blocks[0].rules[2];
  EXPECT_EQ(r.antecedent.size(), 1u);
  EXPECT_EQ(r.antecedent[0].term, 2u);
  ASSERT_EQ(r.consequent.size(), 2u);
  EXPECT_EQ(r.consequent[1].output, 1u);
  EXPECT_EQ(r.consequent[1].term, 2u);
  ASSERT_TRUE(r.weight.has_value());
  EXPECT_EQ(*r.weight, 0.5);
}

TEST(Fll, EvaluatesTheReferenceWorkedValues) {
  const Model m = read_ok(kDemo);
  auto ev = Evaluator::create(m);
  ASSERT_TRUE(ev) << ev.error.format();
  // error = 4: ZERO 0.6, POS 0.4 x 0.5; u1 = (0.6*0.58 + 0.2*0.72)/0.8, u2 = 0.6*0.5 + 0.2*0.3.
  const auto y = ev.value->evaluate({4.0});
  EXPECT_NEAR(y[0], 0.615, 1e-15);
  EXPECT_NEAR(y[1], 0.36, 1e-15);
  // Outside every term: no rule fires, default nan.
  const auto z = ev.value->evaluate({-45.0});
  EXPECT_TRUE(std::isnan(z[0]));
  EXPECT_TRUE(std::isnan(z[1]));
}

TEST(Fll, RoundTripIsLosslessAtFullPrecision) {
  const std::string path = std::string(BICOPTER_INTEROP_DATA) + "/features.fll";
  const Model a = read_ok(interop_test::slurp(path));
  auto text = write_fll(a);
  ASSERT_TRUE(text) << text.error.format();
  const Model b = read_ok(*text.value);
  auto text2 = write_fll(b);
  ASSERT_TRUE(text2);
  EXPECT_EQ(*text.value, *text2.value);  // a fixed point after one write
  // Numbers that 3 decimals would lose survive.
  Model c = a;
  c.inputs[0].terms[1].params[2] = 1.0 / 3.0;
  c.outputs[0].terms[0].params[0] = 0.1 + 0.2;
  c.outputs[0].default_value = -1e-300;
  const Model d = read_ok(*write_fll(c).value);
  EXPECT_EQ(d.inputs[0].terms[1].params[2], 1.0 / 3.0);
  EXPECT_EQ(d.outputs[0].terms[0].params[0], 0.1 + 0.2);
  EXPECT_EQ(d.outputs[0].default_value, -1e-300);
  EXPECT_EQ(d.inputs[0].terms[0].params[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.inputs[0].terms[1].height, 0.8);
}

TEST(Fll, KeepsEveryOption) {
  const Model m =
      read_ok(interop_test::slurp(std::string(BICOPTER_INTEROP_DATA) + "/features.fll"));
  EXPECT_EQ(m.description.substr(0, 6), "shapes");
  EXPECT_TRUE(m.inputs[0].lock_range);
  EXPECT_EQ(m.inputs[0].description, "clamped input");
  EXPECT_TRUE(m.outputs[0].lock_range);
  EXPECT_EQ(m.outputs[1].aggregation, "Maximum");
  EXPECT_EQ(m.outputs[1].default_value, 0.5);
  EXPECT_EQ(m.outputs[2].defuzzifier_type, "Automatic");
  EXPECT_TRUE(m.outputs[2].lock_previous);
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].conjunction, "AlgebraicProduct");
  EXPECT_EQ(m.blocks[0].implication, "AlgebraicProduct");
  EXPECT_EQ(m.blocks[1].disjunction, "Maximum");
  EXPECT_TRUE(m.blocks[1].rules[0].antecedent[0].any);
  EXPECT_TRUE(m.blocks[0].rules[1].antecedent[1].negated);
  // Every shape the engine has appears.
  std::set<TermKind> kinds;
  for (const auto& v : m.inputs) {
    for (const auto& t : v.terms) kinds.insert(t.kind);
  }
  EXPECT_EQ(kinds.size(), 10u);
}

TEST(Fll, AcceptsOlderKeyNamesAndComments) {
  const Model m = read_ok(R"(Engine: e   # comment
InputVariable: x
  range: 0 1
  term: A Triangle 0 0.5 1
OutputVariable: y
  accumulation: none
  defuzzifier: WeightedAverage
  lock-valid: true
  term: c Constant 1
RuleBlock:
  rule: if x is A then y is c
)");
  EXPECT_TRUE(m.outputs[0].lock_previous);
  EXPECT_EQ(m.outputs[0].defuzzifier_type, "Automatic");
  EXPECT_EQ(m.blocks[0].name, "");
}

TEST(Fll, LinearWithoutConstantMeansZeroConstant) {
  const Model m = read_ok(R"(Engine: e
InputVariable: x
  term: A Triangle -1 0 1
OutputVariable: y
  term: l Linear 2
RuleBlock: b
  rule: if x is A then y is l
)");
  auto ev = Evaluator::create(m);
  ASSERT_TRUE(ev);
  EXPECT_DOUBLE_EQ(ev.value->evaluate({0.5})[0], 1.0);
}
