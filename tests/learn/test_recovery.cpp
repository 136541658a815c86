// The learner recovers a known TSK from its own noise-free samples: the consequents to 1e-6
// (premises given, or learned from the uniform start), the premises too when they are learned.
// The true terms sit up to 0.15 of a spacing from the uniform start: the premise fit is local
// (Levenberg–Marquardt), and from farther away a Gaussian partition can end in another minimum
// (4 Gaussians shifted by up to 0.2 spacings stop at an RMSE of 0.032 %, docs/learn.md).
#include <cmath>

#include <gtest/gtest.h>

#include "truth.hpp"

namespace {

struct Case {
  const char* name;
  learn::Shape shape;
  std::vector<int> terms;  ///< per input: e, then de
  bool learn_premises;
};

const Case kCases[] = {
    {"e_triangles_given", learn::Shape::Triangle, {7}, false},
    {"e_de_triangles_given", learn::Shape::Triangle, {5, 3}, false},
    {"e_gaussians_given", learn::Shape::Gaussian, {5}, false},
    {"e_triangles_learned", learn::Shape::Triangle, {5}, true},
    {"e_gaussians_learned", learn::Shape::Gaussian, {4}, true},
    {"e_de_gaussians_learned", learn::Shape::Gaussian, {3, 3}, true},
};

learn::Partition partition_of(const Case& c) {
  learn::Partition p;
  p.shape = c.shape;
  const char* names[] = {"e", "de"};
  const double spans[] = {20.0, 60.0};
  for (std::size_t i = 0; i < c.terms.size(); ++i)
    p.inputs.push_back({names[i], -spans[i], spans[i], c.terms[i]});
  return p;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

class Recovery : public ::testing::TestWithParam<Case> {};

TEST_P(Recovery, ConsequentsToOneInAMillion) {
  const Case& c = GetParam();
  const learn::Partition p = partition_of(c);
  const std::vector<double> premises = learn_test::shifted_premises(p, 0.15, 7);
  const learn::Consequents truth = learn_test::random_consequents(p, 2, 11);
  const learn::Data train = learn_test::samples_of(p, premises, truth, 600, 0.0, 1);
  const learn::Data validation = learn_test::samples_of(p, premises, truth, 200, 0.0, 2);
  learn::Options o;
  o.learn_premises = c.learn_premises;
  o.max_epochs = 60;
  const std::vector<double> start = c.learn_premises ? learn::uniform_premises(p) : premises;
  const learn::Learned l = learn::learn(p, start, train, validation, o);
  ASSERT_EQ(l.consequents.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j)
    EXPECT_LE(max_abs_difference(l.consequents[j], truth[j]), 1e-6)
        << c.name << " output " << j << ", stop: " << l.stop_reason;
  if (c.learn_premises) {
    EXPECT_LE(max_abs_difference(l.premises, premises), 1e-6) << c.name;
    EXPECT_GT(l.history.size(), 2u);  // it had to move the premises to get there
  }
  EXPECT_LE(l.validation_rmse, 1e-6) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Learn, Recovery, ::testing::ValuesIn(kCases),
                         [](const auto& test) { return std::string(test.param.name); });

}  // namespace
