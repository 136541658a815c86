// The general engine: inference semantics, fallbacks and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tsk.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A worked example whose outputs were checked with fuzzylite 6.0 and Octave's
// fuzzy-logic-toolkit: one input, NEG/ZERO/POS, u1 first order (weighted average), u2 constants
// (weighted sum), the third rule weighted 0.5.
using Demo = tsk::Engine<double, 1, 2, 3, 3>;

Demo make_demo() {
  Demo e;
  const tsk::Index x = e.add_input({-30.0, 30.0, false});
  const tsk::Index u1 = e.add_output({tsk::Defuzzifier::WeightedAverage});
  const tsk::Index u2 = e.add_output({tsk::Defuzzifier::WeightedSum});
  const tsk::Index neg = e.add_term(x, tsk::trapezoid(-40.0, -30.0, -10.0, 0.0));
  const tsk::Index zero = e.add_term(x, tsk::triangle(-10.0, 0.0, 10.0));
  const tsk::Index pos = e.add_term(x, tsk::trapezoid(0.0, 10.0, 30.0, 40.0));
  const double slopes[] = {0.005, 0.020, 0.005};
  const double offsets[] = {0.3, 0.5, 0.7};
  const double constants[] = {0.7, 0.5, 0.3};
  const tsk::Index terms[] = {neg, zero, pos};
  for (int i = 0; i < 3; ++i) {
    const tsk::Index r = e.add_rule(i == 2 ? 0.5 : 1.0);
    e.add_condition(r, terms[i]);
    e.set_linear(r, u1, {slopes[i]}, offsets[i]);
    e.set_constant(r, u2, constants[i]);
  }
  return e;
}

TEST(Engine, WorkedExampleMatchesReference) {
  Demo e = make_demo();
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double y[2] = {};
  double x = 4.0;
  ASSERT_EQ(e.evaluate(&x, y), tsk::Status::Ok);
  EXPECT_NEAR(y[0], 0.615, 1e-12);  // (0.6*0.58 + 0.2*0.72) / 0.8
  EXPECT_NEAR(y[1], 0.36, 1e-12);   // 0.6*0.5 + 0.2*0.3
  x = -4.0;
  ASSERT_EQ(e.evaluate(&x, y), tsk::Status::Ok);
  EXPECT_NEAR(y[0], 0.364, 1e-12);
  x = 25.0;
  ASSERT_EQ(e.evaluate(&x, y), tsk::Status::Ok);
  EXPECT_NEAR(y[0], 0.825, 1e-12);
  EXPECT_NEAR(y[1], 0.15, 1e-12);  // 0.5 * 0.3
}

// Two inputs, one rule whose degree is the conjunction of 0.25 and 0.75.
tsk::Engine<double, 2, 1, 2, 2> two_inputs(tsk::Conjunction c, bool negate_second) {
  tsk::Engine<double, 2, 1, 2, 2> e;
  const tsk::Index a = e.add_input();
  const tsk::Index b = e.add_input();
  const tsk::Index y = e.add_output({tsk::Defuzzifier::WeightedSum});
  const tsk::Index ta = e.add_term(a, tsk::ramp(0.0, 4.0));
  const tsk::Index tb = e.add_term(b, tsk::ramp(0.0, 4.0));
  e.set_conjunction(c);
  const tsk::Index r = e.add_rule(0.5);
  e.add_condition(r, ta);
  e.add_condition(r, tb, negate_second);
  e.set_linear(r, y, {1.0, 10.0}, 100.0);  // z = 100 + a + 10 b
  return e;
}

TEST(Engine, ConjunctionMinimumAndProduct) {
  const double in[2] = {1.0, 3.0};  // mu_a = 0.25, mu_b = 0.75
  const double z = 100.0 + 1.0 + 30.0;
  double y = 0;
  auto min_engine = two_inputs(tsk::Conjunction::Minimum, false);
  ASSERT_EQ(min_engine.validate(), tsk::Status::Ok);
  ASSERT_EQ(min_engine.evaluate(in, &y), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(y, 0.5 * 0.25 * z);
  auto prod_engine = two_inputs(tsk::Conjunction::Product, false);
  ASSERT_EQ(prod_engine.validate(), tsk::Status::Ok);
  ASSERT_EQ(prod_engine.evaluate(in, &y), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(y, 0.5 * 0.25 * 0.75 * z);
}

TEST(Engine, NegatedCondition) {
  const double in[2] = {1.0, 3.0};  // mu_a = 0.25, not mu_b = 0.25
  double y = 0;
  auto e = two_inputs(tsk::Conjunction::Product, true);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  ASSERT_EQ(e.evaluate(in, &y), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(y, 0.5 * 0.25 * 0.25 * 131.0);
}

TEST(Engine, RuleWeightsShiftTheAverage) {
  // Two constant rules on the same full-membership term: the weights alone set the average.
  tsk::Engine<double, 1, 1, 1, 2> e;
  const tsk::Index x = e.add_input();
  const tsk::Index y = e.add_output();
  const tsk::Index all = e.add_term(x, tsk::rectangle(-1.0, 1.0));
  const tsk::Index r1 = e.add_rule(1.0);
  e.add_condition(r1, all);
  e.set_constant(r1, y, 10.0);
  const tsk::Index r2 = e.add_rule(0.25);
  e.add_condition(r2, all);
  e.set_constant(r2, y, 20.0);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 0.0, out = 0.0;
  ASSERT_EQ(e.evaluate(&in, &out), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(out, (10.0 + 0.25 * 20.0) / 1.25);
}

TEST(Engine, NoRuleFiredGivesFallback) {
  tsk::Engine<double, 1, 2, 1, 1> e;
  const tsk::Index x = e.add_input();
  e.add_output({tsk::Defuzzifier::WeightedAverage, 42.0});
  e.add_output({tsk::Defuzzifier::WeightedSum, -3.0});
  const tsk::Index t = e.add_term(x, tsk::triangle(-1.0, 0.0, 1.0));
  const tsk::Index r = e.add_rule();
  e.add_condition(r, t);
  e.set_constant(r, 0, 1.0);
  e.set_constant(r, 1, 1.0);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 5.0, out[2] = {0, 0};
  EXPECT_EQ(e.evaluate(&in, out), tsk::Status::NoRuleFired);
  EXPECT_EQ(out[0], 42.0);
  EXPECT_EQ(out[1], -3.0);
}

TEST(Engine, OutputWithoutConcludingRuleFallsBackAlone) {
  tsk::Engine<double, 1, 2, 1, 1> e;
  const tsk::Index x = e.add_input();
  e.add_output();
  e.add_output({tsk::Defuzzifier::WeightedAverage, 7.0});
  const tsk::Index r = e.add_rule();
  e.add_condition(r, e.add_term(x, tsk::rectangle(-1.0, 1.0)));
  e.set_constant(r, 0, 2.0);  // the rule says nothing about output 1
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 0.0, out[2] = {};
  EXPECT_EQ(e.evaluate(&in, out), tsk::Status::NoRuleFired);
  EXPECT_EQ(out[0], 2.0);
  EXPECT_EQ(out[1], 7.0);
}

TEST(Engine, FiringThreshold) {
  tsk::Engine<double, 1, 1, 2, 2> e;
  const tsk::Index x = e.add_input();
  e.add_output({tsk::Defuzzifier::WeightedAverage, -1.0});
  const tsk::Index weak = e.add_term(x, tsk::ramp(0.0, 1.0));
  const tsk::Index r = e.add_rule();
  e.add_condition(r, weak);
  e.set_constant(r, 0, 5.0);
  e.set_firing_threshold(1e-6);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 5e-7, out = 0;  // degree 5e-7 < 1e-6: ignored, as fuzzylite does
  EXPECT_EQ(e.evaluate(&in, &out), tsk::Status::NoRuleFired);
  EXPECT_EQ(out, -1.0);
  in = 1e-6;  // at the threshold: fires
  EXPECT_EQ(e.evaluate(&in, &out), tsk::Status::Ok);
  EXPECT_EQ(out, 5.0);
}

TEST(Engine, NonFiniteInputsGiveFallbackAndStatus) {
  Demo e = make_demo();
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  for (double bad : {kNaN, kInf, -kInf}) {
    double y[2] = {123.0, 456.0};
    EXPECT_EQ(e.evaluate(&bad, y), tsk::Status::NonFiniteInput);
    EXPECT_EQ(y[0], 0.0);
    EXPECT_EQ(y[1], 0.0);
  }
}

TEST(Engine, ClampsInputsAndOutputsWhenAsked) {
  tsk::Engine<double, 1, 1, 1, 1> e;
  const tsk::Index x = e.add_input({-1.0, 1.0, true});
  e.add_output({tsk::Defuzzifier::WeightedAverage, 0.0, true, 0.0, 1.5});
  const tsk::Index r = e.add_rule();
  e.add_condition(r, e.add_term(x, tsk::ramp(-1.0, 1.0)));
  e.set_linear(r, 0, {1.0}, 1.0);  // z = 1 + x
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 10.0, out = 0;  // clamped to 1: mu = 1, z = 2, then the output clamps to 1.5
  ASSERT_EQ(e.evaluate(&in, &out), tsk::Status::Ok);
  EXPECT_EQ(out, 1.5);
  in = 0.0;
  ASSERT_EQ(e.evaluate(&in, &out), tsk::Status::Ok);
  EXPECT_EQ(out, 1.0);
}

TEST(Engine, OverflowingConsequentFallsBack) {
  tsk::Engine<double, 1, 1, 1, 2> e;
  const tsk::Index x = e.add_input();
  e.add_output({tsk::Defuzzifier::WeightedSum, 9.0});
  const tsk::Index t = e.add_term(x, tsk::rectangle(-1e300, 1e300));
  for (double c : {1e308, -1e308}) {
    const tsk::Index r = e.add_rule();
    e.add_condition(r, t);
    e.set_linear(r, 0, {c}, 0.0);
  }
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double in = 1e10, out = 0;  // +inf + -inf
  EXPECT_EQ(e.evaluate(&in, &out), tsk::Status::NonFiniteOutput);
  EXPECT_EQ(out, 9.0);
}

TEST(Engine, EvaluateBeforeValidateFallsBack) {
  Demo e = make_demo();
  double in = 0, y[2] = {1, 1};
  EXPECT_EQ(e.evaluate(&in, y), tsk::Status::NotValidated);
  EXPECT_EQ(y[0], 0.0);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  e.set_conjunction(tsk::Conjunction::Product);  // any change asks for validation again
  EXPECT_EQ(e.evaluate(&in, y), tsk::Status::NotValidated);
}

TEST(EngineValidation, CapacityAndIndices) {
  tsk::Engine<double, 1, 1, 1, 1> e;
  const tsk::Index x = e.add_input();
  EXPECT_EQ(e.add_input(), tsk::kNoIndex);
  EXPECT_EQ(e.build_status(), tsk::Status::CapacityExceeded);
  EXPECT_EQ(e.add_term(7, tsk::rectangle(0.0, 1.0)), tsk::kNoIndex);
  e.add_term(x, tsk::rectangle(0.0, 1.0));
  EXPECT_EQ(e.validate(), tsk::Status::CapacityExceeded);  // the first error is kept

  tsk::Engine<double, 1, 1, 1, 1> f;
  f.add_input();
  f.add_output();
  const tsk::Index r = f.add_rule();
  EXPECT_EQ(f.add_condition(r, 3), tsk::Status::IndexOutOfRange);
  EXPECT_EQ(f.set_constant(r, 5, 1.0), tsk::Status::IndexOutOfRange);
  EXPECT_EQ(f.validate(), tsk::Status::IndexOutOfRange);
}

TEST(EngineValidation, EmptyAndInvalidDefinitions) {
  tsk::Engine<double, 1, 1, 1, 1> empty;
  EXPECT_EQ(empty.validate(), tsk::Status::EmptyDefinition);

  auto build = [](double weight, double fallback, tsk::Term<double> term, bool conclude) {
    tsk::Engine<double, 1, 1, 1, 1> e;
    const tsk::Index x = e.add_input();
    e.add_output({tsk::Defuzzifier::WeightedAverage, fallback});
    const tsk::Index t = e.add_term(x, term);
    const tsk::Index r = e.add_rule(weight);
    e.add_condition(r, t);
    if (conclude) e.set_constant(r, 0, 1.0);
    return e.validate();
  };
  const auto tri = tsk::triangle(-1.0, 0.0, 1.0);
  EXPECT_EQ(build(1.0, 0.0, tri, true), tsk::Status::Ok);
  EXPECT_EQ(build(1.5, 0.0, tri, true), tsk::Status::InvalidParameter);
  EXPECT_EQ(build(kNaN, 0.0, tri, true), tsk::Status::InvalidParameter);
  EXPECT_EQ(build(1.0, kNaN, tri, true), tsk::Status::InvalidParameter);
  EXPECT_EQ(build(1.0, 0.0, tsk::triangle(1.0, 0.0, -1.0), true), tsk::Status::UnsortedParameters);
  EXPECT_EQ(build(1.0, 0.0, tri, false), tsk::Status::EmptyRuleBase);

  tsk::Engine<double, 1, 1, 1, 1> no_rules;
  no_rules.add_term(no_rules.add_input(), tri);
  no_rules.add_output();
  EXPECT_EQ(no_rules.validate(), tsk::Status::EmptyRuleBase);

  tsk::Engine<double, 1, 1, 1, 1> no_condition;
  no_condition.add_term(no_condition.add_input(), tri);
  no_condition.add_output();
  no_condition.set_constant(no_condition.add_rule(), 0, 1.0);
  EXPECT_EQ(no_condition.validate(), tsk::Status::EmptyRuleBase);

  tsk::Engine<double, 1, 1, 1, 1> bad_range;
  bad_range.add_term(bad_range.add_input({1.0, -1.0, true}), tri);
  bad_range.add_output();
  const tsk::Index r = bad_range.add_rule();
  bad_range.add_condition(r, 0);
  bad_range.set_constant(r, 0, 1.0);
  EXPECT_EQ(bad_range.validate(), tsk::Status::UnsortedParameters);
}

TEST(Status, NamesAreDistinct) {
  EXPECT_STREQ(tsk::to_string(tsk::Status::Ok), "ok");
  EXPECT_STREQ(tsk::to_string(tsk::Status::NoRuleFired), "no rule fired");
  EXPECT_STRNE(tsk::to_string(tsk::Status::NotAPartition),
               tsk::to_string(tsk::Status::UnsupportedTerm));
}

}  // namespace
