// The paper-shaped system (tests/support/paper_shaped.hpp) as a fuzzylite engine, against both
// tsk engines: the fast path (PartitionEngine) and the general Engine.
#include <gtest/gtest.h>

#include <fl/Headers.h>

#include <cstddef>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "fl_terms.hpp"
#include "max_diff.hpp"
#include "paper_shaped.hpp"
#include "random_terms.hpp"

namespace {

using flcheck::MaxDiff;
using paper_shaped::kOutputs;
using paper_shaped::kTerms;

constexpr int kRandomInputs = 30000;
constexpr double kTolerance = 1e-9;

// e on [-30, 30] with the 15 terms; u1, u2 with one fl::Linear r1..r15 per rule; aggregation
// none; WeightedAverage TakagiSugeno; rules "if e is VLN then u1 is r1 and u2 is r1", ...
struct FlPaper {
  std::unique_ptr<fl::Engine> engine = std::make_unique<fl::Engine>("paper_shaped");
  fl::InputVariable* e = nullptr;
  fl::OutputVariable* u[kOutputs] = {};

  FlPaper() {
    e = new fl::InputVariable("e", -paper_shaped::kRangeDeg, paper_shaped::kRangeDeg);
    for (std::size_t i = 0; i < kTerms; ++i) {
      e->addTerm(flcheck::to_fl(paper_shaped::term<double>(i), paper_shaped::kNames[i]).release());
    }
    engine->addInputVariable(e);
    for (std::size_t o = 0; o < kOutputs; ++o) {
      u[o] = new fl::OutputVariable("u" + std::to_string(o + 1), -fl::inf, fl::inf);
      u[o]->setAggregation(nullptr);
      u[o]->setDefuzzifier(new fl::WeightedAverage(fl::WeightedAverage::TakagiSugeno));
      for (std::size_t i = 0; i < kTerms; ++i) {
        const std::vector<double> k = {paper_shaped::slope(i, o), paper_shaped::offset(i, o)};
        u[o]->addTerm(new fl::Linear(rule_name(i), k, engine.get()));
      }
      engine->addOutputVariable(u[o]);
    }
    auto* rules = new fl::RuleBlock("rules");
    rules->setActivation(new fl::General);
    for (std::size_t i = 0; i < kTerms; ++i) {
      const std::string text = "if e is " + std::string(paper_shaped::kNames[i]) + " then u1 is " +
                               rule_name(i) + " and u2 is " + rule_name(i);
      rules->addRule(fl::Rule::parse(text, engine.get()));
    }
    engine->addRuleBlock(rules);
  }

  static std::string rule_name(std::size_t i) { return "r" + std::to_string(i + 1); }

  void evaluate(double x, double* out) {
    e->setValue(x);
    engine->process();
    for (std::size_t o = 0; o < kOutputs; ++o) out[o] = u[o]->getValue();
  }
};

TEST(PaperShaped, BothEnginesMatchFuzzylite) {
  paper_shaped::Fast<double> fast;
  paper_shaped::General<double> general;
  fast.set_firing_threshold(1e-6);  // before build(), which validates
  general.set_firing_threshold(1e-6);
  ASSERT_EQ(paper_shaped::build(fast), tsk::Status::Ok);
  ASSERT_EQ(paper_shaped::build(general), tsk::Status::Ok);
  FlPaper theirs;

  std::vector<double> xs = {-paper_shaped::kRangeDeg, paper_shaped::kRangeDeg};
  for (std::size_t i = 0; i < kTerms; ++i) {
    for (double p : flcheck::breakpoints(paper_shaped::term<double>(i))) xs.push_back(p);
  }
  const std::size_t num_breakpoints = xs.size();
  flcheck::Rng rng(0x9A9E5ULL);
  long skipped = 0;
  while (xs.size() < num_breakpoints + kRandomInputs) {
    const double x = flcheck::uniform(rng, -paper_shaped::kRangeDeg, paper_shaped::kRangeDeg);
    bool in_band = false;
    for (std::size_t i = 0; i < kTerms; ++i) {
      in_band = in_band || flcheck::in_tolerance_band(paper_shaped::term<double>(i), x);
    }
    if (in_band) {
      ++skipped;  // fuzzylite snaps to the breakpoint there, by design (fl_terms.hpp)
      continue;
    }
    xs.push_back(x);
  }

  MaxDiff fast_diff, general_diff;
  for (const double x : xs) {
    double y_fl[kOutputs], y_fast[kOutputs], y_general[kOutputs];
    theirs.evaluate(x, y_fl);
    ASSERT_EQ(fast.evaluate(x, y_fast), tsk::Status::Ok) << "x=" << x;
    ASSERT_EQ(general.evaluate(&x, y_general), tsk::Status::Ok) << "x=" << x;
    for (std::size_t o = 0; o < kOutputs; ++o) {
      const auto where = [&](std::ostream& s) { s << "x=" << x << ", u" << o + 1; };
      fast_diff.add(y_fast[o], y_fl[o], where);
      general_diff.add(y_general[o], y_fl[o], where);
    }
  }
  EXPECT_LE(fast_diff.max(), kTolerance) << fast_diff.where();
  EXPECT_LE(general_diff.max(), kTolerance) << general_diff.where();
  std::cout << "[ fuzzylite ] paper-shaped: " << xs.size() << " inputs (" << num_breakpoints
            << " breakpoints; " << skipped << " random draws in a tolerance band, skipped), max "
            << "|diff| PartitionEngine " << fast_diff.max() << ", Engine " << general_diff.max()
            << '\n';
  RecordProperty("inputs_evaluated", std::to_string(xs.size()));
  RecordProperty("max_abs_diff_partition", flcheck::str(fast_diff.max()));
  RecordProperty("max_abs_diff_engine", flcheck::str(general_diff.max()));
}

}  // namespace
