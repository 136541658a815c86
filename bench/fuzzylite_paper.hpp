// The paper-shaped system (tests/support/paper_shaped.hpp) as a fuzzylite 6.0 engine.
//
// Same input, terms and rules as paper_shaped::build(): InputVariable e on [-30, 30] with the 15
// terms VLN..VLP (Trapezoid shoulders with infinite outer vertices, Triangles elsewhere), two
// OutputVariables u1, u2 holding one fl::Linear term r1..r15 per rule (coefficients {a_i, b_i}),
// no aggregation, WeightedAverage(TakagiSugeno), and one rule per term:
//   if e is VLN then u1 is r1 and u2 is r1
// Used by bench_tsk and by instructions_driver, so both measure the same engine.
#ifndef BICOPTER_BENCH_FUZZYLITE_PAPER_HPP
#define BICOPTER_BENCH_FUZZYLITE_PAPER_HPP

#include <fl/Headers.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "paper_shaped.hpp"

namespace fuzzylite_paper {

/// The engine and the three variables the benchmark touches (owned by the engine).
struct System {
  std::unique_ptr<fl::Engine> engine;
  fl::InputVariable* e = nullptr;
  fl::OutputVariable* u[paper_shaped::kOutputs] = {};

  /// One evaluation, the way a fuzzylite user writes it.
  void evaluate(double x, double* out) {
    e->setValue(x);
    engine->process();
    for (std::size_t o = 0; o < paper_shaped::kOutputs; ++o) out[o] = u[o]->getValue();
  }
};

inline fl::Term* make_term(std::size_t i) {
  using paper_shaped::kNames;
  using paper_shaped::kPeaks;
  using paper_shaped::kTerms;
  const double inf = std::numeric_limits<double>::infinity();
  if (i == 0) return new fl::Trapezoid(kNames[0], -inf, -inf, kPeaks[0], kPeaks[1]);
  if (i == kTerms - 1) {
    return new fl::Trapezoid(kNames[i], kPeaks[kTerms - 2], kPeaks[kTerms - 1], inf, inf);
  }
  return new fl::Triangle(kNames[i], kPeaks[i - 1], kPeaks[i], kPeaks[i + 1]);
}

inline std::string rule_name(std::size_t i) { return "r" + std::to_string(i + 1); }

/// Builds the engine; ready() is checked so a broken definition fails loudly.
inline System make() {
  using paper_shaped::kOutputs;
  using paper_shaped::kRangeDeg;
  using paper_shaped::kTerms;
  System s;
  s.engine = std::make_unique<fl::Engine>("paper_shaped");

  s.e = new fl::InputVariable("e", -kRangeDeg, kRangeDeg);
  for (std::size_t i = 0; i < kTerms; ++i) s.e->addTerm(make_term(i));
  s.engine->addInputVariable(s.e);

  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < kOutputs; ++o) {
    auto* u = new fl::OutputVariable("u" + std::to_string(o + 1), -inf, inf);
    u->setAggregation(fl::null);
    u->setDefuzzifier(new fl::WeightedAverage(fl::WeightedAverage::TakagiSugeno));
    u->setDefaultValue(fl::nan);
    u->setLockPreviousValue(false);
    for (std::size_t i = 0; i < kTerms; ++i) {
      const std::vector<double> coefficients = {paper_shaped::slope(i, o),
                                                paper_shaped::offset(i, o)};
      u->addTerm(new fl::Linear(rule_name(i), coefficients, s.engine.get()));
    }
    s.engine->addOutputVariable(u);
    s.u[o] = u;
  }

  auto* rules = new fl::RuleBlock("rules");
  rules->setConjunction(fl::null);
  rules->setDisjunction(fl::null);
  rules->setImplication(fl::null);
  rules->setActivation(new fl::General);
  for (std::size_t i = 0; i < kTerms; ++i) {
    std::string text = "if e is " + std::string(paper_shaped::kNames[i]) + " then";
    for (std::size_t o = 0; o < kOutputs; ++o) {
      text += (o == 0 ? " u" : " and u") + std::to_string(o + 1) + " is " + rule_name(i);
    }
    rules->addRule(fl::Rule::parse(text, s.engine.get()));
  }
  s.engine->addRuleBlock(rules);

  std::string status;
  if (!s.engine->isReady(&status)) {
    throw fl::Exception("fuzzylite paper-shaped engine not ready: " + status, FL_AT);
  }
  return s;
}

}  // namespace fuzzylite_paper

#endif  // BICOPTER_BENCH_FUZZYLITE_PAPER_HPP
