// RK4 against an independent reference: the analytic solution of the linear model.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/plant.hpp"
#include "sim/rk4.hpp"

namespace {

// θ(t) of J·θ'' + bθ' + kθ = 0 from (θ0, 0), underdamped.
double analytic_theta(double t, double theta0, double wn, double zeta) {
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return theta0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

double error_at(double h, double t_end) {
  sim::PlantParams p;
  p.model = sim::PlantModel::Linear;
  const sim::BarConstants c = sim::bar_constants(p, {});
  sim::BarState x{0.2, 0.0};
  const auto n = static_cast<int>(std::lround(t_end / h));
  for (int i = 0; i < n; ++i) {
    x = sim::rk4_step(x, h, [&](const sim::BarState& s) { return sim::derivatives(s, {}, p, c); });
  }
  return std::fabs(x.theta_rad - analytic_theta(t_end, 0.2, 2.0, 0.1));
}

TEST(Rk4, MatchesTheAnalyticSolutionAtOneMillisecond) { EXPECT_LT(error_at(0.001, 10.0), 1e-12); }

TEST(Rk4, IsFourthOrder) {
  const double coarse = error_at(0.04, 10.0);
  const double fine = error_at(0.02, 10.0);
  EXPECT_GT(coarse / fine, 14.0);  // 2⁴ = 16
  EXPECT_LT(coarse / fine, 18.0);
}

TEST(Rk4, IntegratesAConstantDerivativeExactly) {
  const double y = sim::rk4_step(1.0, 0.5, [](double) { return 3.0; });
  EXPECT_DOUBLE_EQ(y, 2.5);
}

}  // namespace
