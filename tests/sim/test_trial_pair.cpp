// Two trials in lockstep (run_trial_pair, RigPair) give each trial exactly what it gives alone:
// every metric and every trace column, bit for bit, for pairs of different plants, controllers,
// disturbances and timing, and for pairs that cannot step together.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/loop.hpp"
#include "sim/metric_fields.hpp"
#include "sim/montecarlo.hpp"
#include "sim/rig_pair.hpp"
#include "sim/scenario.hpp"
#include "test_disturbances.hpp"

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;

struct Lane {
  std::string scenario;
  std::vector<std::string> overrides;
  bool disturbances = false;
  int randomised_trial = -1;  // ≥ 0: that Monte Carlo trial's randomised plant
};

struct Case {
  const char* name;
  Lane lane[2];
};

sim::Scenario scenario_of(const Lane& l) {
  sim::Scenario s = sim::load_scenario(kSource + "/" + l.scenario, l.overrides);
  if (l.disturbances) add_test_disturbances(s.config.disturbance);
  if (l.randomised_trial >= 0) {
    s.config.montecarlo.randomise = true;
    s.config = sim::trial_config(s.config, l.randomised_trial);
  }
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
bool same_bits(const std::vector<int>& a, const std::vector<int>& b) { return a == b; }

void expect_same(const sim::TrialResult& got, const sim::TrialResult& want, const char* name,
                 int lane) {
  for (const sim::MetricField& f : sim::kMetricFields) {
    for (const auto& [g, w] :
         {std::pair{&got.truth, &want.truth}, {&got.estimate, &want.estimate}}) {
      const double a = g->*f.member, b = w->*f.member;
      EXPECT_TRUE(std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)))
          << name << " lane " << lane << ": " << f.name << " " << a << " vs " << b;
    }
  }
  std::size_t i = 0, differing = 0;
  std::vector<const void*> want_columns;
  sim::for_each_column(want.trace, [&](const auto& column) { want_columns.push_back(&column); });
  sim::for_each_column(got.trace, [&](const auto& column) {
    using Column = std::decay_t<decltype(column)>;
    if (!same_bits(column, *static_cast<const Column*>(want_columns[i++]))) ++differing;
  });
  EXPECT_EQ(differing, 0u) << name << " lane " << lane << ": trace columns differ";
  EXPECT_FALSE(got.trace.theta_deg.empty()) << name;
}

TEST(TrialPair, EachTrialIsBitIdenticalToItsTrialAlone) {
  const Case cases[] = {
      {"same scenario, two randomised plants",
       {{"scenarios/track_10.toml", {}, false, 0}, {"scenarios/track_10.toml", {}, false, 1}}},
      {"TSK and PID, disturbances on one",
       {{"scenarios/track_10.toml", {}, true},
        {"scenarios/track_10.toml", {"controller.kind=\"pid\""}, false}}},
      {"hard-stop contact beside a payload",
       {{"scenarios/robust_rotor2_high.toml", {}},
        {"scenarios/robust_rotor2_high.toml", {"controller.kind=\"pid\""}, true}}},
      {"sensor delay, lever arm, half-millisecond steps",
       {{"scenarios/track_10.toml",
         {"estimator.kind=\"kalman_bias\"", "imu.lever_arm_m=0.03", "loop.compute_delay_s=0.004",
          "imu.dlpf_cfg=5", "esc.frame_rate_hz=333.0", "loop.plant_step_s=0.0005"}},
        {"scenarios/track_10.toml", {"loop.plant_step_s=0.0005", "plant.aero_damping=false"}}}},
      {"linear plant beside a nonlinear one",
       {{"scenarios/step_10.toml", {"controller.kind=\"lqr\"", "plant.model=\"linear\""}},
        {"scenarios/step_10.toml", {"controller.kind=\"lqr\""}}}},
      {"different lengths: one after the other",
       {{"scenarios/track_10.toml", {"loop.duration_s=4.0"}},
        {"scenarios/track_10.toml", {}, false, 2}}},
      {"different plant steps: one after the other",
       {{"scenarios/track_10.toml", {"loop.plant_step_s=0.0005"}},
        {"scenarios/track_10.toml", {}}}},
  };
  for (const Case& c : cases) {
    sim::Scenario s[2] = {scenario_of(c.lane[0]), scenario_of(c.lane[1])};
    std::unique_ptr<sim::Controller> controllers[2] = {sim::make_controller(s[0]),
                                                       sim::make_controller(s[1])};
    sim::TrialResult alone[2], paired[2];
    for (int l = 0; l < 2; ++l) alone[l] = sim::run_trial(s[l].config, *controllers[l]);
    const sim::SimConfig* configs[2] = {&s[0].config, &s[1].config};
    sim::Controller* workers[2] = {controllers[0].get(), controllers[1].get()};
    const sim::Recording recordings[2] = {sim::Recording::Trace, sim::Recording::Trace};
    sim::TrialResult* results[2] = {&paired[0], &paired[1]};
    sim::run_trial_pair(configs, workers, recordings, results);
    for (int l = 0; l < 2; ++l) expect_same(paired[l], alone[l], c.name, l);
  }
}

// The lanes' plant steps against RigModel::step from states that take every branch: the stops,
// a payload, aero damping off, and turns too large for angle addition.
TEST(TrialPair, PlantStepsMatchTheScalarStepInEveryLane) {
  sim::SimConfig c[2];
  c[1].plant.payload_mass_kg = 0.05;
  c[1].plant.payload_position_m = -0.2;
  c[1].plant.aero_damping = false;
  c[1].plant.inertia_kg_m2 = 0.02;
  const sim::RotorAero aero{{1.53e-5, 1.45e-5}};
  sim::RigModel models[2];
  sim::RigStep steps[2];
  for (int l = 0; l < 2; ++l) {
    models[l] = {
        &c[l].plant, {&c[l].rotor[0], &c[l].rotor[1]}, sim::bar_constants(c[l].plant, aero)};
    steps[l] = sim::rig_step(models[l].rotor, 0.001);
  }
  const sim::RigModel* const model_ptrs[2] = {&models[0], &models[1]};
  const sim::RigStep* const step_ptrs[2] = {&steps[0], &steps[1]};
  const sim::RigPair pair(model_ptrs, step_ptrs);
  const double states[][4] = {{0.1, 0.5, 300.0, 200.0},  {-0.2, -3.0, 100.0, 400.0},
                              {0.80, 2.0, 250.0, 250.0}, {-0.83, -1.0, 0.0, 500.0},
                              {0.3, 30.0, 300.0, 320.0}, {0.0, 0.002, 240.0, 240.0},
                              {1.7, -25.0, 50.0, 60.0},  {-0.0, -0.004, 0.0, 0.0}};
  const double steady[][2] = {{250.0, 260.0}, {400.0, 100.0}, {0.0, 0.0}, {300.0, 300.0}};
  int compared = 0;
  for (const auto& a : states) {
    for (const auto& b : states) {
      for (const auto& w : steady) {
        sim::RigState x[2] = {{a[0], a[1], {a[2], a[3]}}, {b[0], b[1], {b[2], b[3]}}};
        sim::RigHold holds[2] = {{{w[0], w[1]}, 0.01}, {{w[1], w[0]}, -0.02}};
        sim::SineCosine sc[2] = {sim::bar_sine_cosine(x[0].theta_rad),
                                 sim::bar_sine_cosine(x[1].theta_rad)};
        sim::RigState want[2];
        sim::SineCosine want_sc[2] = {sc[0], sc[1]};
        for (int l = 0; l < 2; ++l) want[l] = models[l].step(x[l], holds[l], steps[l], want_sc[l]);
        pair.step(holds, x, sc);
        for (int l = 0; l < 2; ++l) {
          const double got_v[6] = {x[l].theta_rad,      x[l].rate_rad_s, x[l].speed_rad_s[0],
                                   x[l].speed_rad_s[1], sc[l].sin,       sc[l].cos};
          const double want_v[6] = {want[l].theta_rad,      want[l].rate_rad_s,
                                    want[l].speed_rad_s[0], want[l].speed_rad_s[1],
                                    want_sc[l].sin,         want_sc[l].cos};
          EXPECT_EQ(std::memcmp(got_v, want_v, sizeof got_v), 0)
              << "lane " << l << " from θ = " << (l == 0 ? a[0] : b[0])
              << ", θ' = " << (l == 0 ? a[1] : b[1]) << ": θ " << got_v[0] << " vs " << want_v[0];
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 8 * 8 * 4 * 2);
}

}  // namespace
