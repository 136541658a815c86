// A damped oscillator x(t) = A·e^(−ζωt)·cos(ω_d t), ω_d = ω√(1 − ζ²), sampled at 200 instants:
// its parameters are recovered exactly from clean data and within the reported σ from noisy data.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fit/least_squares.hpp"

namespace {

struct Truth {
  double omega = 6.0, zeta = 0.08, amplitude = 1.5;
};

double oscillator(double omega, double zeta, double amplitude, double t) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  return amplitude * std::exp(-zeta * omega * t) * std::cos(wd * t);
}

std::vector<double> samples(const Truth& truth, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> y;
  for (int k = 0; k < 200; ++k)
    y.push_back(oscillator(truth.omega, truth.zeta, truth.amplitude, 0.025 * k) + noise * n(rng));
  return y;
}

std::vector<fit::Parameter> priors() {
  return {{"omega_rad_s", 1.0, 20.0, true, 4.0, "test prior"},
          {"zeta", 0.0, 0.5, false, 0.2, "test prior"},
          {"amplitude", 0.1, 5.0, false, 1.0, "test prior"}};
}

fit::ResidualFunction residuals_for(const std::vector<double>& y, double scale) {
  return [y, scale](const std::vector<double>& x) {
    std::vector<double> r;
    for (std::size_t k = 0; k < y.size(); ++k)
      r.push_back((y[k] - oscillator(x[0], x[1], x[2], 0.025 * static_cast<double>(k))) / scale);
    return r;
  };
}

fit::Stages stages() {
  fit::Stages s;
  s.global_algorithm = "GN_DIRECT_L";
  s.global_evals = 300;
  s.max_evals = 2000;
  s.xtol_rel = 1e-10;
  return s;
}

TEST(LeastSquares, RecoversAnOscillatorFromCleanData) {
  const Truth truth;
  const fit::LeastSquares f =
      fit::least_squares(priors(), stages(), residuals_for(samples(truth, 0.0, 1), 1.0));
  ASSERT_EQ(f.minimum.best.size(), 3u);
  EXPECT_NEAR(f.minimum.best[0], truth.omega, 1e-5 * truth.omega);
  EXPECT_NEAR(f.minimum.best[1], truth.zeta, 1e-5 * truth.zeta);
  EXPECT_NEAR(f.minimum.best[2], truth.amplitude, 1e-5 * truth.amplitude);
  EXPECT_LT(f.uncertainty.sum_of_squares, 1e-12);
  EXPECT_LT(f.minimum.best_cost, f.minimum.start_cost);
  for (const fit::Estimate& e : f.uncertainty.estimates) {
    EXPECT_TRUE(e.identified) << e.name;
    EXPECT_FALSE(e.at_bound) << e.name;
  }
}

// 20 noise realisations at σ_noise = 0.05: the reported σ is the spread the estimates really
// have (each estimate within 3σ of the truth, and the mean |error|/σ near √(2/π) ≈ 0.8).
TEST(LeastSquares, ReportedSigmaCoversTheTruthUnderNoise) {
  const Truth truth;
  const double noise = 0.05;
  const double t[3] = {truth.omega, truth.zeta, truth.amplitude};
  double mean_z[3] = {0.0, 0.0, 0.0};
  const int runs = 20;
  for (int seed = 1; seed <= runs; ++seed) {
    const fit::LeastSquares f = fit::least_squares(
        priors(), stages(),
        residuals_for(samples(truth, noise, static_cast<unsigned>(seed)), noise));
    // residuals scaled by the noise: σ² estimates 1
    EXPECT_NEAR(f.uncertainty.sigma2, 1.0, 0.35) << "seed " << seed;
    for (int i = 0; i < 3; ++i) {
      const fit::Estimate& e = f.uncertainty.estimates[static_cast<std::size_t>(i)];
      ASSERT_TRUE(e.identified);
      ASSERT_GT(e.sigma, 0.0);
      const double z = std::fabs(e.value - t[i]) / e.sigma;
      EXPECT_LT(z, 3.0) << e.name << " seed " << seed << ": " << e.value << " ± " << e.sigma;
      mean_z[i] += z / runs;
    }
  }
  for (double z : mean_z) {
    EXPECT_GT(z, 0.4);
    EXPECT_LT(z, 1.3);
  }
}

// y = a·b·t pins down only the product: the direction along which a·b stays constant has a
// vanishing singular value, and a and b are reported unidentified; c (an offset) is pinned.
TEST(Uncertainty, AProductOfTwoParametersIsNotIdentified) {
  const std::vector<fit::Parameter> p = {{"a", 0.5, 4.0, false, 2.0, "test"},
                                         {"b", 0.5, 4.0, false, 1.5, "test"},
                                         {"c", -1.0, 1.0, false, 0.25, "test"}};
  const auto r = [](const std::vector<double>& x) {
    std::vector<double> out;
    for (int k = 0; k < 50; ++k) out.push_back(x[0] * x[1] * 0.1 * k + x[2] - (0.3 * k + 0.25));
    return out;
  };
  const fit::Uncertainty u = fit::uncertainty(p, {2.0, 1.5, 0.25}, r);
  ASSERT_EQ(u.estimates.size(), 3u);
  EXPECT_FALSE(u.estimates[0].identified);
  EXPECT_FALSE(u.estimates[1].identified);
  EXPECT_TRUE(u.estimates[2].identified);
  EXPECT_TRUE(std::isinf(u.estimates[0].sigma));
  ASSERT_EQ(u.directions.size(), 3u);
  EXPECT_LT(u.directions[2].relative, 1e-6);
  EXPECT_NE(fit::table(u).find("not identified"), std::string::npos);
}

// Two parameters with data on both: their correlation is reported, and it matches the
// analytic one of a straight-line fit y = m·t + q over t ∈ [0, 1] (−√3/2 at equal weights).
TEST(Uncertainty, StraightLineCorrelationMatchesTheAnalyticValue) {
  const std::vector<fit::Parameter> p = {{"m", -5.0, 5.0, false, 1.0, "test"},
                                         {"q", -5.0, 5.0, false, 0.0, "test"}};
  constexpr int n = 1001;  // a constant: the lambda reads it without capturing it
  const auto r = [](const std::vector<double>& x) {
    std::vector<double> out;
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / (n - 1);
      out.push_back(x[0] * t + x[1] - (t + ((k % 2) ? 0.01 : -0.01)));
    }
    return out;
  };
  const fit::Uncertainty u = fit::uncertainty(p, {1.0, 0.0}, r);
  EXPECT_NEAR(u.correlation[0][1], -std::sqrt(3.0) / 2.0, 2e-3);
  EXPECT_EQ(u.estimates[0].most_correlated, "q");
}

}  // namespace
