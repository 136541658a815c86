// Levenberg–Marquardt and the linear least squares of the fitting layer: exact recovery on clean
// data, the prior kept along what the data do not determine, an observer that stops, errors.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fit/levenberg_marquardt.hpp"
#include "fit/linear_least_squares.hpp"

namespace {

// y = A·e^(−k·t) + c at 100 instants.
std::vector<double> decay(double a, double k, double c) {
  std::vector<double> y;
  for (int i = 0; i < 100; ++i) y.push_back(a * std::exp(-k * 0.05 * i) + c);
  return y;
}

const std::vector<fit::Parameter> kPriors = {{"a", 0.1, 10.0, true, 1.0, "test prior"},
                                             {"k", 0.1, 5.0, true, 0.5, "test prior"},
                                             {"c", -2.0, 2.0, false, 0.0, "test prior"}};

fit::ResidualFunction residuals_to(const std::vector<double>& y) {
  return [y](const std::vector<double>& x) {
    const std::vector<double> m = decay(x[0], x[1], x[2]);
    std::vector<double> r;
    for (std::size_t i = 0; i < y.size(); ++i) r.push_back(y[i] - m[i]);
    return r;
  };
}

TEST(LevenbergMarquardt, RecoversADecayFromCleanData) {
  const fit::MarquardtResult r =
      fit::levenberg_marquardt(kPriors, residuals_to(decay(3.0, 1.7, -0.4)));
  ASSERT_EQ(r.best.size(), 3u);
  EXPECT_NEAR(r.best[0], 3.0, 1e-8);
  EXPECT_NEAR(r.best[1], 1.7, 1e-8);
  EXPECT_NEAR(r.best[2], -0.4, 1e-8);
  EXPECT_LT(r.best_cost, 1e-16);
  EXPECT_GT(r.start_cost, 1.0);
  EXPECT_GT(r.iterations, 2);
}

TEST(LevenbergMarquardt, TheObserverStopsIt) {
  int seen = 0;
  const fit::MarquardtResult r = fit::levenberg_marquardt(
      kPriors, residuals_to(decay(3.0, 1.7, -0.4)), {}, [&](const fit::MarquardtStep& s) {
        ++seen;
        EXPECT_EQ(s.iteration, seen);
        return s.iteration < 2;
      });
  EXPECT_EQ(r.stop_reason, "observer");
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(seen, 2);
}

TEST(LevenbergMarquardt, AResidualVectorThatChangesLengthIsAnError) {
  int calls = 0;
  EXPECT_THROW(fit::levenberg_marquardt(kPriors,
                                        [&](const std::vector<double>&) {
                                          return std::vector<double>(++calls > 1 ? 4 : 5, 1.0);
                                        }),
               fit::FitError);
}

fit::Matrix random_matrix(std::size_t rows, std::size_t cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  fit::Matrix a(rows, cols);
  for (double& v : a.values) v = u(rng);
  return a;
}

std::vector<double> times(const fit::Matrix& a, const std::vector<double>& x) {
  std::vector<double> b(a.rows, 0.0);
  for (std::size_t r = 0; r < a.rows; ++r)
    for (std::size_t c = 0; c < a.cols; ++c) b[r] += a(r, c) * x[c];
  return b;
}

TEST(LinearLeastSquares, SolvesAnOverdeterminedSystemExactly) {
  const fit::Matrix a = random_matrix(20, 3, 1);
  const std::vector<double> x = {1.5, -2.0, 1e3};
  const fit::LinearSolution s = fit::linear_least_squares(a, {times(a, x)}, {{9.0, 9.0, 9.0}});
  EXPECT_EQ(s.rank, 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.x[0][i], x[i], 1e-9 * std::fabs(x[i]));
}

// Two equal columns: the data fix x0 + x1 only; along x0 − x1 the prior's value is kept.
TEST(LinearLeastSquares, KeepsThePriorAlongWhatTheDataDoNotDetermine) {
  fit::Matrix a = random_matrix(20, 3, 2);
  for (std::size_t r = 0; r < a.rows; ++r) a(r, 1) = a(r, 0);
  const std::vector<double> x = {2.0, 1.0, -1.0};
  const std::vector<double> prior = {5.0, -3.0, 0.0};
  const fit::LinearSolution s = fit::linear_least_squares(a, {times(a, x)}, {prior});
  EXPECT_EQ(s.rank, 2u);
  EXPECT_NEAR(s.x[0][0] + s.x[0][1], 3.0, 1e-12);
  EXPECT_NEAR(s.x[0][0] - s.x[0][1], prior[0] - prior[1], 1e-12);
  EXPECT_NEAR(s.x[0][2], -1.0, 1e-12);
}

TEST(LinearLeastSquares, MismatchedSizesAreErrors) {
  const fit::Matrix a = random_matrix(5, 2, 3);
  EXPECT_THROW(fit::linear_least_squares(a, {{1.0, 2.0}}), fit::FitError);
  EXPECT_THROW(fit::linear_least_squares(a, {std::vector<double>(5, 1.0)}, {{1.0}}), fit::FitError);
  EXPECT_THROW(fit::linear_least_squares(fit::Matrix(5, 0), {std::vector<double>(5, 1.0)}),
               fit::FitError);
}

}  // namespace
