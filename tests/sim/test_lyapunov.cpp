// The trace's Lyapunov columns (paper §2.2): V and V' recomputed from the trace's own state and
// thrust columns, and V' integrating to the change of V on the paper's linear plant.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/loop.hpp"
#include "sim/scenario.hpp"
#include "sim/units.hpp"

namespace {

sim::TrialResult track_10(const std::vector<std::string>& overrides) {
  const sim::Scenario s =
      sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/scenarios/track_10.toml", overrides,
                         {std::string(BICOPTER_SOURCE_DIR) + "/controllers/pid.toml"});
  auto c = sim::make_controller(s);
  return sim::run_trial(s.config, *c);
}

TEST(Lyapunov, ColumnsAreThePapersFormulasOnTheTrueState) {
  const sim::TrialResult r = track_10({"plant.model=\"linear\""});
  const sim::PlantParams p;  // defaults: the scenario does not change the bar
  const sim::Trace& t = r.trace;
  ASSERT_EQ(t.energy_j.size(), t.size());
  ASSERT_EQ(t.energy_rate_w.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double theta = sim::deg_to_rad(t.theta_deg[k]);
    const double w = sim::deg_to_rad(t.rate_deg_s[k]);
    const double u = p.arm_m * (t.thrust_n[0][k] - t.thrust_n[1][k]);
    const double v = 0.5 * p.inertia_kg_m2 * w * w + 0.5 * p.restoring_n_m_per_rad * theta * theta;
    const double vdot = -p.bearing_damping_n_m_s_per_rad * w * w + u * w;  // linear: b = b_bear
    EXPECT_NEAR(t.energy_j[k], v, 1e-9 * (1.0 + std::fabs(v))) << k;
    EXPECT_NEAR(t.energy_rate_w[k], vdot, 1e-9 * (1.0 + std::fabs(vdot))) << k;
  }
}

TEST(Lyapunov, RateIntegratesToTheChangeOfEnergyOnTheLinearPlant) {
  const sim::TrialResult r = track_10({"plant.model=\"linear\""});
  const sim::Trace& t = r.trace;
  double integral = 0.0, magnitude = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double dt = t.t_s[k] - t.t_s[k - 1];
    integral += 0.5 * (t.energy_rate_w[k] + t.energy_rate_w[k - 1]) * dt;
    magnitude += 0.5 * (std::fabs(t.energy_rate_w[k]) + std::fabs(t.energy_rate_w[k - 1])) * dt;
  }
  const double change = t.energy_j.back() - t.energy_j.front();
  ASSERT_GT(magnitude, 1e-4);  // the move does put energy in and take it out
  EXPECT_NEAR(integral, change, 0.05 * magnitude);
}

TEST(Lyapunov, NonlinearPlantAddsTheHeaveDampingToB) {
  const sim::TrialResult r = track_10({});
  const sim::PlantParams p;
  const sim::Trace& t = r.trace;
  int damped_more = 0, moving = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double w = sim::deg_to_rad(t.rate_deg_s[k]);
    if (std::fabs(w) < 0.05) continue;
    ++moving;
    const double u = p.arm_m * (t.thrust_n[0][k] - t.thrust_n[1][k]);
    const double bearing_only = -p.bearing_damping_n_m_s_per_rad * w * w + u * w;
    damped_more += t.energy_rate_w[k] < bearing_only ? 1 : 0;
  }
  ASSERT_GT(moving, 10);
  EXPECT_EQ(damped_more, moving);
}

}  // namespace
