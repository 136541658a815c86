// The linear least squares' ridge towards a prior: its closed form where A's columns are
// orthogonal (λ in A's own units, so a weak column goes to the prior), a singular A made well
// posed, and a ridge that is not a finite value ≥ 0 refused.
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fit/linear_least_squares.hpp"
#include "fit/parameter.hpp"

namespace {

std::vector<double> times(const fit::Matrix& a, const std::vector<double>& x) {
  std::vector<double> b(a.rows, 0.0);
  for (std::size_t r = 0; r < a.rows; ++r)
    for (std::size_t c = 0; c < a.cols; ++c) b[r] += a(r, c) * x[c];
  return b;
}

fit::LinearSolution ridge_solve(const fit::Matrix& a, const std::vector<double>& b,
                                const std::vector<double>& prior, double rho) {
  fit::LinearOptions o;
  o.ridge = rho;
  return fit::linear_least_squares(a, {b}, {prior}, o);
}

// Columns of a 4 × 4 Hadamard matrix scaled by s = 1, 1e-4, 1e4: orthogonal, ‖a_i‖² = 4s_i².
// Each unknown then solves its own problem, x_i = (‖a_i‖²·x*_i + λ·p_i)/(‖a_i‖² + λ), with
// λ = ρ·Σ‖a_i‖²/3 ≈ 0.0133 for ρ = 1e-10: the 1e-4 column (‖a‖² = 4e-8) takes the prior to 3e-5,
// the unit one moves by 0.3 % of the way, the 1e4 one keeps the data's value to 3e-10.
TEST(RidgeLeastSquares, MatchesTheClosedFormOnOrthogonalColumns) {
  const double sign[4][3] = {{1, 1, 1}, {1, -1, 1}, {1, 1, -1}, {1, -1, -1}};
  const double scale[3] = {1.0, 1e-4, 1e4};
  fit::Matrix a(4, 3);
  double norm2 = 0.0;
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      a(r, c) = sign[r][c] * scale[c];
      norm2 += a(r, c) * a(r, c);
    }
  }
  const std::vector<double> truth = {2.0, -3.0, 5e-4}, prior = {1.0, 7.0, 9.0};
  const double rho = 1e-10, lambda = rho * norm2 / 3.0;
  const fit::LinearSolution s = ridge_solve(a, times(a, truth), prior, rho);
  EXPECT_EQ(s.rank, 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double col2 = 4.0 * scale[i] * scale[i];
    const double expected = (col2 * truth[i] + lambda * prior[i]) / (col2 + lambda);
    EXPECT_NEAR(s.x[0][i], expected, 1e-12 * std::abs(expected)) << "unknown " << i;
  }
  EXPECT_NEAR(s.x[0][1], prior[1], 1e-4);
  EXPECT_GT(std::abs(s.x[0][0] - truth[0]), 1e-3);
  EXPECT_NEAR(s.x[0][2], truth[2], 1e-9);
}

// Two equal columns: the data fix x0 + x1 only. The ridge makes the problem well posed (full
// rank) and, the data not seeing x0 − x1, keeps the prior's difference exactly.
TEST(RidgeLeastSquares, MakesASingularProblemWellPosed) {
  fit::Matrix a(6, 3);
  for (std::size_t r = 0; r < 6; ++r) {
    const double t = static_cast<double>(r);
    a(r, 0) = a(r, 1) = 1.0 + 0.5 * t;
    a(r, 2) = std::cos(t);
  }
  const std::vector<double> truth = {2.0, 1.0, -1.0}, prior = {5.0, -3.0, 0.0};
  const fit::LinearSolution s = ridge_solve(a, times(a, truth), prior, 1e-10);
  EXPECT_EQ(s.rank, 3u);
  EXPECT_NEAR(s.x[0][0] - s.x[0][1], prior[0] - prior[1], 1e-9);
  EXPECT_NEAR(s.x[0][0] + s.x[0][1], 3.0, 1e-8);
  EXPECT_NEAR(s.x[0][2], -1.0, 1e-8);
}

struct BadRidge {
  const char* name;
  double ridge;
};

// gtest names the parameter in a failure by this.
void PrintTo(const BadRidge& p, std::ostream* os) { *os << p.name; }

class RidgeErrors : public ::testing::TestWithParam<BadRidge> {};

TEST_P(RidgeErrors, AreRefused) {
  fit::Matrix a(3, 1);
  a.values = {1.0, 2.0, 3.0};
  try {
    ridge_solve(a, {1.0, 2.0, 3.0}, {0.0}, GetParam().ridge);
    FAIL() << "no error";
  } catch (const fit::FitError& e) {
    EXPECT_EQ(std::string(e.what()), "the ridge must be finite and not negative");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, RidgeErrors,
    ::testing::Values(BadRidge{"negative", -1e-10},
                      BadRidge{"nan", std::numeric_limits<double>::quiet_NaN()},
                      BadRidge{"infinite", std::numeric_limits<double>::infinity()}),
    [](const ::testing::TestParamInfo<BadRidge>& i) { return i.param.name; });

}  // namespace
