// The one-input fast path: same numbers as the general engine, its own validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "paper_shaped.hpp"
#include "tsk.hpp"

namespace {

using paper_shaped::Fast;
using paper_shaped::General;

TEST(Partition, MatchesGeneralEngineOnPaperShapedSystem) {
  Fast<double> fast;
  General<double> general;
  ASSERT_EQ(paper_shaped::build(fast), tsk::Status::Ok);
  ASSERT_EQ(paper_shaped::build(general), tsk::Status::Ok);
  double worst = 0;
  auto check = [&](double x) {
    double a[2] = {}, b[2] = {};
    ASSERT_EQ(fast.evaluate(x, a), general.evaluate(&x, b)) << x;
    for (int o = 0; o < 2; ++o) worst = std::fmax(worst, std::fabs(a[o] - b[o]));
  };
  for (int k = -40000; k <= 40000; ++k) check(k * 1e-3);
  for (double p : paper_shaped::kPeaks) {
    check(p);
    check(std::nextafter(p, -1e9));
    check(std::nextafter(p, 1e9));
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(Partition, HandComputedValue) {
  // e = 0.3 lies between VSP's peak 0.25 and SP's peak 0.5 (Z ends at 0.25): VSP = 0.8, SP = 0.2.
  Fast<double> e;
  ASSERT_EQ(paper_shaped::build(e), tsk::Status::Ok);
  double y[2] = {};
  ASSERT_EQ(e.evaluate(0.3, y), tsk::Status::Ok);
  const double z8 = paper_shaped::slope(8, 0) * 0.3 + paper_shaped::offset(8, 0);
  const double z9 = paper_shaped::slope(9, 0) * 0.3 + paper_shaped::offset(9, 0);
  EXPECT_NEAR(y[0], 0.8 * z8 + 0.2 * z9, 1e-12);
}

// The fired rules are the terms evaluate() weighs, with its degrees: at most two on the paper's
// partition, and none for a non-finite input.
TEST(Partition, ForEachFiredVisitsTheFiringTermsWithTheirDegrees) {
  Fast<double> e;
  ASSERT_EQ(paper_shaped::build(e), tsk::Status::Ok);
  struct Row {
    double x;
    int count;
    tsk::Index first;
    double first_degree;
  };
  const Row rows[] = {
      {0.3, 2, 8, 0.8},   // VSP 0.8, SP 0.2 (as in HandComputedValue)
      {0.25, 1, 8, 1.0},  // VSP's peak: Z and SP are 0 there
      {-1e6, 1, 0, 1.0},  // beyond the range only the left shoulder fires
      {2.0, 2, 11, 2.0 / 3.0},
  };
  for (const Row& r : rows) {
    int count = 0;
    tsk::Index first = tsk::kNoIndex;
    double first_degree = 0.0;
    const double total = e.for_each_fired(r.x, [&](tsk::Index i, double w) {
      if (count++ == 0) {
        first = i;
        first_degree = w;
      }
    });
    EXPECT_EQ(count, r.count) << r.x;
    EXPECT_EQ(first, r.first) << r.x;
    EXPECT_NEAR(first_degree, r.first_degree, 1e-12) << r.x;
    EXPECT_NEAR(total, 1.0, 1e-12) << r.x;  // a partition of unity
  }
  int calls = 0;
  EXPECT_EQ(e.for_each_fired(std::nan(""), [&](tsk::Index, double) { ++calls; }), 0.0);
  EXPECT_EQ(calls, 0);
}

TEST(Partition, ShouldersHoldBeyondTheRange) {
  Fast<double> e;
  ASSERT_EQ(paper_shaped::build(e), tsk::Status::Ok);
  double y[2] = {};
  ASSERT_EQ(e.evaluate(-1e6, y), tsk::Status::Ok);  // only VLN fires: y = a_1 e + b_1
  EXPECT_NEAR(y[0], paper_shaped::slope(0, 0) * -1e6 + paper_shaped::offset(0, 0), 1e-6);
  ASSERT_EQ(e.evaluate(1e6, y), tsk::Status::Ok);
  EXPECT_NEAR(y[1], paper_shaped::slope(14, 1) * 1e6 + paper_shaped::offset(14, 1), 1e-6);
}

TEST(Partition, InputClampHoldsTheEdgeValue) {
  Fast<double> e;
  ASSERT_EQ(paper_shaped::build(e), tsk::Status::Ok);
  e.set_input({-30.0, 30.0, true});
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double edge[2], beyond[2] = {};
  ASSERT_EQ(e.evaluate(30.0, edge), tsk::Status::Ok);
  ASSERT_EQ(e.evaluate(500.0, beyond), tsk::Status::Ok);
  EXPECT_EQ(edge[0], beyond[0]);
  EXPECT_EQ(edge[1], beyond[1]);
}

TEST(Partition, GapsAndNonFiniteInputsFallBack) {
  tsk::PartitionEngine<double, 2, 1> e;
  e.add_output({tsk::Defuzzifier::WeightedAverage, 50.0});
  e.set_constant(e.add_term(tsk::triangle(-2.0, -1.0, 0.0)), 0, 10.0);
  e.set_constant(e.add_term(tsk::triangle(1.0, 2.0, 3.0)), 0, 20.0);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double y = 0;
  EXPECT_EQ(e.evaluate(0.5, &y), tsk::Status::NoRuleFired);
  EXPECT_EQ(y, 50.0);
  EXPECT_EQ(e.evaluate(std::numeric_limits<double>::quiet_NaN(), &y), tsk::Status::NonFiniteInput);
  EXPECT_EQ(y, 50.0);
  EXPECT_EQ(e.evaluate(-std::numeric_limits<double>::infinity(), &y), tsk::Status::NonFiniteInput);
  EXPECT_EQ(e.evaluate(2.0, &y), tsk::Status::Ok);
  EXPECT_EQ(y, 20.0);
}

TEST(Partition, WeightsAndWeightedSum) {
  tsk::PartitionEngine<double, 2, 2> e;
  e.add_output({tsk::Defuzzifier::WeightedAverage});
  e.add_output({tsk::Defuzzifier::WeightedSum});
  const tsk::Index a = e.add_term(tsk::triangle(-1.0, 0.0, 1.0), 0.5);
  const tsk::Index b = e.add_term(tsk::triangle(0.0, 1.0, 2.0));
  for (tsk::Index o = 0; o < 2; ++o) {
    e.set_constant(a, o, 10.0);
    e.set_linear(b, o, 2.0, 20.0);
  }
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double y[2] = {};
  ASSERT_EQ(e.evaluate(0.25, y), tsk::Status::Ok);  // degrees 0.5 * 0.75 and 0.25
  const double wa = 0.375, wb = 0.25, zb = 20.5;
  EXPECT_NEAR(y[0], (wa * 10.0 + wb * zb) / (wa + wb), 1e-12);
  EXPECT_NEAR(y[1], wa * 10.0 + wb * zb, 1e-12);
}

TEST(Partition, FiringThresholdMatchesGeneralEngine) {
  tsk::PartitionEngine<double, 1, 1> e;
  e.add_output({tsk::Defuzzifier::WeightedAverage, -1.0});
  e.set_constant(e.add_term(tsk::trapezoid(0.0, 1.0, 2.0, 3.0)), 0, 5.0);
  e.set_firing_threshold(1e-6);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double y = 0;
  EXPECT_EQ(e.evaluate(5e-7, &y), tsk::Status::NoRuleFired);
  EXPECT_EQ(e.evaluate(2e-6, &y), tsk::Status::Ok);
  EXPECT_EQ(y, 5.0);
}

TEST(Partition, RectanglesAndDegenerateTerms) {
  tsk::PartitionEngine<double, 3, 1> e;
  e.add_output();
  e.set_constant(e.add_term(tsk::rectangle(-2.0, -1.0)), 0, 1.0);
  e.set_constant(e.add_term(tsk::triangle(-1.0, -1.0, 1.0)), 0, 2.0);
  e.set_constant(e.add_term(tsk::trapezoid(1.0, 1.0, 3.0, 3.0)), 0, 3.0);
  ASSERT_EQ(e.validate(), tsk::Status::Ok);
  double y = 0;
  ASSERT_EQ(e.evaluate(-1.0, &y), tsk::Status::Ok);  // rectangle 1 and vertical edge 1
  EXPECT_DOUBLE_EQ(y, 1.5);
  ASSERT_EQ(e.evaluate(0.0, &y), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(y, 2.0);
  ASSERT_EQ(e.evaluate(3.0, &y), tsk::Status::Ok);
  EXPECT_DOUBLE_EQ(y, 3.0);
}

TEST(PartitionValidation, RejectsWhatTheFastPathCannotDo) {
  tsk::PartitionEngine<double, 2, 1> unordered;
  unordered.add_output();
  unordered.add_term(tsk::triangle(0.0, 1.0, 2.0));
  unordered.add_term(tsk::triangle(-2.0, -1.0, 0.0));
  EXPECT_EQ(unordered.validate(), tsk::Status::NotAPartition);

  tsk::PartitionEngine<double, 2, 1> curved;
  curved.add_output();
  curved.add_term(tsk::gaussian(0.0, 1.0));
  EXPECT_EQ(curved.validate(), tsk::Status::UnsupportedTerm);

  tsk::PartitionEngine<double, 1, 1> full;
  full.add_output();
  full.add_term(tsk::triangle(0.0, 1.0, 2.0));
  EXPECT_EQ(full.add_term(tsk::triangle(1.0, 2.0, 3.0)), tsk::kNoIndex);
  EXPECT_EQ(full.validate(), tsk::Status::CapacityExceeded);

  tsk::PartitionEngine<double, 1, 1> bad;
  bad.add_output();
  const tsk::Index t = bad.add_term(tsk::triangle(0.0, 1.0, 2.0), 2.0);
  EXPECT_EQ(bad.validate(), tsk::Status::InvalidParameter);  // weight > 1
  EXPECT_EQ(bad.set_linear(t, 3, 1.0, 1.0), tsk::Status::IndexOutOfRange);

  tsk::PartitionEngine<double, 1, 1> empty;
  EXPECT_EQ(empty.validate(), tsk::Status::EmptyDefinition);

  tsk::PartitionEngine<double, 1, 1> infinite;
  infinite.add_output();
  infinite.set_linear(infinite.add_term(tsk::triangle(0.0, 1.0, 2.0)), 0,
                      std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_EQ(infinite.validate(), tsk::Status::InvalidParameter);
}

}  // namespace
