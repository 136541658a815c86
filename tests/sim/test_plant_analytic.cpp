// The plant against closed-form answers: free oscillation of the linear model, equilibrium
// under constant thrust, and the Lyapunov energy without input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/plant.hpp"
#include "sim/rk4.hpp"

namespace {

using sim::BarInput;
using sim::BarState;
using sim::PlantModel;
using sim::PlantParams;

PlantParams linear_plant() {
  PlantParams p;
  p.model = PlantModel::Linear;  // J = 0.015, b = 0.006, k = 0.06: ω_n = 2 rad/s, ζ = 0.1
  return p;
}

std::vector<BarState> simulate(const PlantParams& p, BarState x, const BarInput& u, double h,
                               double t_end) {
  const sim::BarConstants c = sim::bar_constants(p, {});
  std::vector<BarState> out{x};
  const auto n = static_cast<int>(std::lround(t_end / h));
  for (int i = 0; i < n; ++i) {
    x = sim::rk4_step(x, h, [&](const BarState& s) { return sim::derivatives(s, u, p, c); });
    out.push_back(x);
  }
  return out;
}

TEST(PlantLinear, FreeOscillationPeriodAndDecayMatchTheory) {
  const PlantParams p = linear_plant();
  const double h = 0.001;
  const auto xs = simulate(p, {0.1, 0.0}, {}, h, 20.0);
  const double wn = std::sqrt(p.restoring_n_m_per_rad / p.inertia_kg_m2);
  const double zeta = p.bearing_damping_n_m_s_per_rad /
                      (2.0 * std::sqrt(p.restoring_n_m_per_rad * p.inertia_kg_m2));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  ASSERT_NEAR(wn, 2.0, 1e-12);
  ASSERT_NEAR(zeta, 0.1, 1e-12);

  // Positive peaks: where the rate crosses zero going down (interpolated).
  std::vector<double> peak_t, peak_theta;
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (xs[i - 1].rate_rad_s > 0.0 && xs[i].rate_rad_s <= 0.0) {
      const double f = xs[i - 1].rate_rad_s / (xs[i - 1].rate_rad_s - xs[i].rate_rad_s);
      peak_t.push_back((static_cast<double>(i - 1) + f) * h);
      peak_theta.push_back(xs[i - 1].theta_rad + f * (xs[i].theta_rad - xs[i - 1].theta_rad));
    }
  }
  ASSERT_GE(peak_t.size(), 4u);
  const double period = 2.0 * M_PI / wd;  // 3.1574 s
  for (std::size_t i = 1; i < peak_t.size(); ++i)
    EXPECT_NEAR(peak_t[i] - peak_t[i - 1], period, 2e-4);
  const double decay = std::exp(-zeta * wn * period);  // peak ratio per period, 0.5335
  for (std::size_t i = 1; i < peak_theta.size(); ++i) {
    EXPECT_NEAR(peak_theta[i] / peak_theta[i - 1], decay, 1e-4);
  }
}

TEST(PlantLinear, EquilibriumUnderConstantThrustIsLDeltaFOverK) {
  const PlantParams p = linear_plant();
  BarInput u;
  u.thrust_n[0] = 1.0;
  u.thrust_n[1] = 0.98;  // L·ΔF = 0.005 N·m → θ = 0.005/0.06 = 0.08333 rad
  const auto xs = simulate(p, {0.0, 0.0}, u, 0.001, 60.0);
  EXPECT_NEAR(xs.back().theta_rad, 0.25 * 0.02 / 0.06, 1e-6);
  EXPECT_NEAR(xs.back().rate_rad_s, 0.0, 1e-6);
}

TEST(PlantNonlinear, EquilibriumUnderConstantThrustSolvesKSinTheta) {
  PlantParams p;  // nonlinear defaults, no friction so the equilibrium is exact
  p.coulomb_torque_n_m = 0.0;
  p.aero_damping = false;
  BarInput u;
  u.thrust_n[0] = 1.05;
  u.thrust_n[1] = 1.0;  // L·ΔF = 0.0125 N·m = k·sin θ → θ = asin(0.20833)
  const auto xs = simulate(p, {0.0, 0.0}, u, 0.001, 80.0);
  EXPECT_NEAR(xs.back().theta_rad, std::asin(0.25 * 0.05 / 0.06), 1e-6);
}

TEST(PlantLinear, EnergyNeverIncreasesWithoutInput) {
  const PlantParams p = linear_plant();
  const auto xs = simulate(p, {0.3, -0.5}, {}, 0.001, 15.0);
  auto energy = [&](const BarState& x) {
    return 0.5 * p.inertia_kg_m2 * x.rate_rad_s * x.rate_rad_s +
           0.5 * p.restoring_n_m_per_rad * x.theta_rad * x.theta_rad;
  };
  const double v0 = energy(xs.front());
  for (std::size_t i = 1; i < xs.size(); ++i)
    ASSERT_LE(energy(xs[i]), energy(xs[i - 1]) + 1e-15) << "step " << i;
  EXPECT_LT(energy(xs.back()), 0.05 * v0);  // V' = −bθ'² drains it
}

TEST(PlantNonlinear, EnergyWithGravityTermNeverIncreasesWithoutInput) {
  PlantParams p;  // sin θ, bearing + Coulomb friction; V = ½Jθ'² + k(1 − cos θ)
  const auto xs = simulate(p, {0.5, 0.0}, {}, 0.001, 15.0);
  auto energy = [&](const BarState& x) {
    return 0.5 * p.inertia_kg_m2 * x.rate_rad_s * x.rate_rad_s +
           p.restoring_n_m_per_rad * (1.0 - std::cos(x.theta_rad));
  };
  for (std::size_t i = 1; i < xs.size(); ++i)
    ASSERT_LE(energy(xs[i]), energy(xs[i - 1]) + 1e-12) << "step " << i;
}

TEST(PlantNonlinear, HardStopHoldsTheBarNearTheLimit) {
  PlantParams p;
  BarInput u;
  u.thrust_n[0] = 8.0;  // 2 N·m, far beyond gravity: the bar hits the +45° stop
  const auto xs = simulate(p, {0.0, 0.0}, u, 0.001, 3.0);
  double max_theta = 0.0;
  for (const BarState& x : xs) max_theta = std::max(max_theta, x.theta_rad);
  // Impact at ≈14 rad/s into a 500 N·m/rad, ζ ≈ 0.5 stop; at rest the penetration is
  // (2 − k·sin θ)/500 ≈ 0.004 rad.
  EXPECT_LT(max_theta, p.stop_angle_rad + 0.06);
  EXPECT_NEAR(xs.back().theta_rad,
              p.stop_angle_rad + (2.0 - 0.06 * std::sin(xs.back().theta_rad)) / 500.0, 1e-4);
}

TEST(PlantNonlinear, AeroDampingIsTheHeaveFormulaAtBaseThrust) {
  PlantParams p;
  sim::RotorAero aero;
  const sim::BarConstants c = sim::bar_constants(p, aero);
  BarInput u;
  const double f = 0.9;  // N per rotor
  u.speed_rad_s[0] = u.speed_rad_s[1] = std::sqrt(f / 1.53e-5);
  // docs/plant.md §2.2: b_aero = 2·L²·0.279·T/v_h, v_h = √(T/(2ρA)) → 0.0117 at 0.9 N.
  const double vh = std::sqrt(f / (2.0 * 1.225 * M_PI * 0.127 * 0.127));
  EXPECT_NEAR(sim::aero_damping(u, p, c), 2.0 * 0.0625 * 0.279 * f / vh, 1e-12);
  EXPECT_NEAR(sim::aero_damping(u, p, c), 0.0117, 2e-4);
}

TEST(PlantNonlinear, SeriesSineMatchesStdSin) {
  for (double x = -1.6; x <= 1.6; x += 1e-3) ASSERT_NEAR(sim::bar_sine(x), std::sin(x), 1e-11) << x;
  EXPECT_DOUBLE_EQ(sim::bar_sine(3.0), std::sin(3.0));  // outside the range: std::sin itself
}

}  // namespace
