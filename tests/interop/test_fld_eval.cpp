// FLD reading and the evaluator's fuzzylite semantics: default, lock-previous, lock-range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fld.hpp"
#include "bicopter/interop/fll.hpp"

using namespace bicopter::interop;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(Fld, HeaderCommentsAndBlankLines) {
  auto d = read_fld("# comment\nx y z\n1 2 3\n\n4 5 nan\n-inf 1e3 0\n", "t.fld", 2);
  ASSERT_TRUE(d) << d.error.format();
  EXPECT_EQ(d.value->header, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(d.value->rows.size(), 4u);
  EXPECT_TRUE(d.value->rows[1].values.empty());  // the blank line is kept
  EXPECT_EQ(d.value->rows[3].values[0], -kInf);
  EXPECT_EQ(d.value->rows[3].values[1], 1000.0);
  auto n = read_fld("0.5 1\n", "t.fld", 1);
  ASSERT_TRUE(n);
  EXPECT_TRUE(n.value->header.empty());
  EXPECT_EQ(format_fld_value(0.1, 9), "0.100000000");
  EXPECT_EQ(format_fld_value(kNaN, 9), "nan");
  EXPECT_EQ(format_fld_value(-kInf, 9), "-inf");
}

namespace {
const char* kModel = R"(Engine: e
InputVariable: x
  range: 0 1
  lock-range: true
  term: A Triangle 0 0.25 0.5
  term: B Triangle 0.5 0.75 1
OutputVariable: keep
  range: 0 1
  default: nan
  lock-previous: true
  term: a Linear 1 0
OutputVariable: dflt
  range: 0 0.5
  lock-range: true
  default: 0.9
  term: a Linear 1 0
OutputVariable: never
  default: -1
  term: c Constant 3
RuleBlock: b
  rule: if x is A then keep is a and dflt is a
)";
}

TEST(Evaluator, DefaultsLockPreviousAndLockRange) {
  auto m = read_fll(kModel, "t.fll");
  ASSERT_TRUE(m) << m.error.format();
  auto ev = Evaluator::create(*m.value);
  ASSERT_TRUE(ev) << ev.error.format();
  Evaluator& e = *ev.value;
  auto y = e.evaluate({0.6});  // no rule fired yet: nan; default 0.9 clamped to 0.5
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y[1], 0.5);
  EXPECT_EQ(y[2], -1.0);  // no rule concludes on it: always its default
  y = e.evaluate({0.2});
  EXPECT_DOUBLE_EQ(y[0], 0.2);
  y = e.evaluate({0.7});  // keep the last valid value
  EXPECT_DOUBLE_EQ(y[0], 0.2);
  y = e.evaluate({-5.0});  // clamped to 0: the triangle's foot, no rule fires
  EXPECT_DOUBLE_EQ(y[0], 0.2);
  y = e.evaluate({kNaN});
  EXPECT_DOUBLE_EQ(y[0], 0.2);
  e.restart();
  y = e.evaluate({0.7});
  EXPECT_TRUE(std::isnan(y[0]));
}

TEST(Evaluator, EnginesAreOnTheHeapWithGenerousCapacities) {
  // One single-output engine per output (so "no rule fired" is known per output).
  EXPECT_LT(sizeof(Evaluator::OutputEngine), 512u * 1024u);
  EXPECT_EQ(Evaluator::OutputEngine::max_inputs, kMaxInputs);
  EXPECT_EQ(Evaluator::OutputEngine::max_rules, kMaxRules);
}

TEST(Evaluator, RejectsModelsBeyondCapacity) {
  std::string text = "Engine: e\n";
  for (int i = 0; i < 17; ++i) text += "InputVariable: x" + std::to_string(i) + "\n";
  auto m = read_fll(text, "t.fll");
  ASSERT_TRUE(m);
  auto ev = Evaluator::create(*m.value);
  ASSERT_FALSE(ev);
  EXPECT_NE(ev.error.message.find("at most 16"), std::string::npos);
}
