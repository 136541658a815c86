// The one linear least squares on ill-conditioned problems with known solutions, plain and with
// the ridge towards a prior. Läuchli's and the Vandermonde matrix have conditions near or beyond
// 1/√ε of double: solved through the normal equations (AᵀA squares it; Eigen's LDLT) they miss
// the reference by 1.2e-4 and 9.3e-8 of the largest unknown, beyond the tolerances asserted here;
// with the design's ridge (ρ = 1e-10) AᵀA + λI still has a condition near 3e10 on Läuchli's, and
// its LDLT misses the ridge solutions below by 7e-7. Levenberg–Marquardt solves its damped step
// by that LDLT, but it iterates, so its steps' errors shrink: it is checked against the same
// references.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fit/levenberg_marquardt.hpp"
#include "fit/linear_least_squares.hpp"

namespace {

struct Problem {
  std::string name;
  fit::Matrix a;
  std::vector<double> x;  ///< the reference solution; b = A·x
  double tolerance;       ///< on every unknown, relative to the largest
};

// gtest names the parameter in a failure by this.
void PrintTo(const Problem& p, std::ostream* os) { *os << p.name; }

std::vector<double> times(const fit::Matrix& a, const std::vector<double>& x) {
  std::vector<double> b(a.rows, 0.0);
  for (std::size_t r = 0; r < a.rows; ++r)
    for (std::size_t c = 0; c < a.cols; ++c) b[r] += a(r, c) * x[c];
  return b;
}

// Läuchli's matrix [1 1 1; ε 0 0; 0 ε 0; 0 0 ε], condition √3/ε: AᵀA (1 + ε² on the diagonal,
// 1 elsewhere) has condition 3/ε², so for ε = 1e-6 the normal equations keep about 4 digits.
fit::Matrix lauchli(double eps) {
  fit::Matrix a(4, 3);
  for (std::size_t c = 0; c < 3; ++c) {
    a(0, c) = 1.0;
    a(c + 1, c) = eps;
  }
  return a;
}

// A degree-7 polynomial on 40 points of [0, 1] in the monomial basis: condition ≈ 1e6.
fit::Matrix vandermonde(std::size_t points, std::size_t degree) {
  fit::Matrix a(points, degree + 1);
  for (std::size_t r = 0; r < points; ++r) {
    const double t = static_cast<double>(r) / static_cast<double>(points - 1);
    double p = 1.0;
    for (std::size_t c = 0; c <= degree; ++c, p *= t) a(r, c) = p;
  }
  return a;
}

// A quadratic whose columns have magnitudes 1 … 1e8 (unknowns in units that differ): the plain
// solve's unit-norm columns make it well posed; unscaled its condition is ≈ 1e10.
fit::Matrix badly_scaled() {
  fit::Matrix a = vandermonde(12, 2);
  for (std::size_t r = 0; r < a.rows; ++r) {
    a(r, 1) *= 1e4;
    a(r, 2) *= 1e8;
  }
  return a;
}

std::vector<Problem> problems() {
  return {{"lauchli_eps_1e6", lauchli(1e-6), {1.0, -2.0, 3.0}, 1e-8},
          {"vandermonde_7", vandermonde(40, 7), {1.0, -3.0, 2.0, 5.0, -4.0, 0.5, 2.0, -1.0}, 1e-8},
          {"badly_scaled", badly_scaled(), {2.0, -1e-4, 3e-8}, 1e-10}};
}

double largest(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

class IllConditioned : public ::testing::TestWithParam<Problem> {};

TEST_P(IllConditioned, ThePlainSolveMatchesTheReference) {
  const Problem& p = GetParam();
  const fit::LinearSolution s = fit::linear_least_squares(p.a, {times(p.a, p.x)});
  EXPECT_EQ(s.rank, p.a.cols);
  for (std::size_t i = 0; i < p.x.size(); ++i)
    EXPECT_NEAR(s.x[0][i], p.x[i], p.tolerance * largest(p.x)) << "unknown " << i;
}

// With the prior at the reference both terms vanish there, so the ridge solution is the
// reference itself, for any ρ: what is left is the solve's own error on the stacked system.
TEST_P(IllConditioned, TheRidgeTowardsTheReferenceKeepsIt) {
  const Problem& p = GetParam();
  for (const double rho : {1e-10, 1e-2}) {
    fit::LinearOptions o;
    o.ridge = rho;
    const fit::LinearSolution s = fit::linear_least_squares(p.a, {times(p.a, p.x)}, {p.x}, o);
    EXPECT_EQ(s.rank, p.a.cols) << "ρ = " << rho;
    for (std::size_t i = 0; i < p.x.size(); ++i)
      EXPECT_NEAR(s.x[0][i], p.x[i], p.tolerance * largest(p.x))
          << "unknown " << i << ", ρ = " << rho;
  }
}

// The same problem as residuals r(x) = A·x − b, unknowns searched within ±10 of the reference.
TEST_P(IllConditioned, TheMarquardtStepsReachTheReference) {
  const Problem& p = GetParam();
  std::vector<fit::Parameter> priors;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double half = 10.0 * std::max(std::abs(p.x[i]), largest(p.x) * 1e-12);
    priors.push_back({"x" + std::to_string(i), p.x[i] - half, p.x[i] + half, false,
                      p.x[i] + 0.3 * half, "test prior"});
  }
  const std::vector<double> b = times(p.a, p.x);
  const fit::MarquardtResult r =
      fit::levenberg_marquardt(priors, [&](const std::vector<double>& x) {
        std::vector<double> res = times(p.a, x);
        for (std::size_t k = 0; k < res.size(); ++k) res[k] -= b[k];
        return res;
      });
  for (std::size_t i = 0; i < p.x.size(); ++i)
    EXPECT_NEAR(r.best[i], p.x[i], 1e3 * p.tolerance * std::abs(p.x[i]) + 1e-12 * largest(p.x))
        << "unknown " << i << ", stopped by " << r.stop_reason;
}

INSTANTIATE_TEST_SUITE_P(Fit, IllConditioned, ::testing::ValuesIn(problems()),
                         [](const ::testing::TestParamInfo<Problem>& i) { return i.param.name; });

// Läuchli's matrix with the design's ridge and a prior away from the data's answer. With
// AᵀA = 11ᵀ + ε²I and μ = ε² + λ, (AᵀA + λI)⁻¹ is (I − 11ᵀ/(μ + 3))/μ, so the solution is
// x = w/μ + (S − W/μ)/(μ + 3)·1 with w = ε²x* + λp, W = Σw and S = Σx*: the sum the first row
// determines stays the data's, and the weak directions (strength ε² ≈ λ/100) go mostly to p.
TEST(RidgeLeastSquares, MatchesTheClosedFormOnLauchlisMatrix) {
  const double eps = 1e-6, rho = 1e-10;
  const fit::Matrix a = lauchli(eps);
  const std::vector<double> truth = {1.0, -2.0, 3.0}, prior = {4.0, 0.5, -1.0};
  const double lambda = rho * (3.0 + 3.0 * eps * eps) / 3.0;  // ρ·‖A‖²/n
  const double mu = eps * eps + lambda;
  double s = 0.0, big_w = 0.0;
  std::vector<double> w;
  for (std::size_t i = 0; i < 3; ++i) {
    s += truth[i];
    w.push_back(eps * eps * truth[i] + lambda * prior[i]);
    big_w += w.back();
  }
  fit::LinearOptions o;
  o.ridge = rho;
  const fit::LinearSolution sol = fit::linear_least_squares(a, {times(a, truth)}, {prior}, o);
  for (std::size_t i = 0; i < 3; ++i) {
    const double expected = w[i] / mu + (s - big_w / mu) / (mu + 3.0);
    EXPECT_NEAR(sol.x[0][i], expected, 1e-9 * largest(prior)) << "unknown " << i;
    // Not the data's answer: the ridge moved every unknown by more than 1 (1.98 … 4.45).
    EXPECT_GT(std::abs(sol.x[0][i] - truth[i]), 1.0) << "unknown " << i;
  }
}

}  // namespace
