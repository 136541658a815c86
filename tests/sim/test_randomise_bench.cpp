// The Monte Carlo draws around the bench it is given (docs/plant.md §10): on the reference bench
// exactly §10's ranges, on any other bench the same relative spread around that bench's values.
// It draws the rig's physics and what its calibration leaves behind, never its configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/config.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"

namespace {

constexpr int kTrials = 400;

sim::SimConfig randomised(const std::function<void(sim::SimConfig&)>& bench) {
  sim::SimConfig c;
  c.montecarlo.randomise = true;
  bench(c);
  return c;
}

struct Draw {
  std::string name;
  std::function<void(sim::SimConfig&)> bench;  // the bench, against the reference bench
  std::function<double(const sim::SimConfig&)> drawn;
  enum { Factor, Offset, Absolute } kind;
  double change;  // bench ÷ reference (Factor) or bench − reference (Offset)
};

double mean_drawn(const sim::SimConfig& base, const Draw& d) {
  double sum = 0.0;
  for (int i = 0; i < kTrials; ++i) sum += d.drawn(sim::trial_config(base, i));
  return sum / kTrials;
}

const std::vector<Draw>& draws() {
  static const std::vector<Draw> table = {
      {"inertia", [](sim::SimConfig& c) { c.plant.inertia_kg_m2 = 0.005; },
       [](const sim::SimConfig& c) { return c.plant.inertia_kg_m2; }, Draw::Factor, 0.005 / 0.015},
      {"restoring", [](sim::SimConfig& c) { c.plant.restoring_n_m_per_rad = 0.15; },
       [](const sim::SimConfig& c) { return c.plant.restoring_n_m_per_rad; }, Draw::Factor, 2.5},
      {"bearing damping", [](sim::SimConfig& c) { c.plant.bearing_damping_n_m_s_per_rad = 0.09; },
       [](const sim::SimConfig& c) { return c.plant.bearing_damping_n_m_s_per_rad; }, Draw::Factor,
       15.0},
      {"arm", [](sim::SimConfig& c) { c.plant.arm_m = 0.4; },
       [](const sim::SimConfig& c) { return c.plant.arm_m; }, Draw::Factor, 1.6},
      {"rotor 1 spin-up",
       [](sim::SimConfig& c) { c.rotor[0].tau_up_s = c.rotor[1].tau_up_s = 0.02; },
       [](const sim::SimConfig& c) { return c.rotor[0].tau_up_s; }, Draw::Factor, 0.02 / 0.06},
      {"rotor 2 thrust", [](sim::SimConfig& c) { c.rotor[1].max_thrust_n = 8.8; },
       [](const sim::SimConfig& c) { return c.rotor[1].max_thrust_n; }, Draw::Factor, 8.8 / 7.6},
      {"rotor 1 start pulse", [](sim::SimConfig& c) { c.rotor[0].start_pulse_us += 60.0; },
       [](const sim::SimConfig& c) { return c.rotor[0].start_pulse_us; }, Draw::Offset, 60.0},
      {"vibration", [](sim::SimConfig& c) { c.imu.vibration_g_rms = 0.005; },
       [](const sim::SimConfig& c) { return c.imu.vibration_g_rms; }, Draw::Factor, 0.1},
      {"lever arm", [](sim::SimConfig& c) { c.imu.lever_arm_m = 0.1; },
       [](const sim::SimConfig& c) { return c.imu.lever_arm_m; }, Draw::Offset, 0.1},
      // A datasheet tolerance: the same for every bench.
      {"gyro zero-rate", [](sim::SimConfig& c) { c.imu.gyro_bias_dps = 2.0; },
       [](const sim::SimConfig& c) { return c.imu.gyro_bias_dps; }, Draw::Absolute, 0.0},
  };
  return table;
}

TEST(RandomiseBench, DrawsFollowTheBench) {
  const sim::SimConfig reference = randomised([](sim::SimConfig&) {});
  for (const Draw& d : draws()) {
    const sim::SimConfig other = randomised(d.bench);
    const double ref_mean = mean_drawn(reference, d);
    const double mean = mean_drawn(other, d);
    switch (d.kind) {
      case Draw::Factor: EXPECT_NEAR(mean / ref_mean, d.change, 1e-9) << d.name; break;
      case Draw::Offset: EXPECT_NEAR(mean - ref_mean, d.change, 1e-9) << d.name; break;
      case Draw::Absolute: EXPECT_EQ(mean, ref_mean) << d.name; break;
    }
  }
}

TEST(RandomiseBench, ReferenceBenchDrawsPlantMdRanges) {
  const sim::SimConfig reference = randomised([](sim::SimConfig&) {});
  double lo = 1.0, hi = 0.0, ratio_lo = 2.0, ratio_hi = 0.0;
  for (int i = 0; i < kTrials; ++i) {
    const sim::SimConfig t = sim::trial_config(reference, i);
    lo = std::min(lo, t.plant.inertia_kg_m2);
    hi = std::max(hi, t.plant.inertia_kg_m2);
    const double ratio = t.rotor[1].max_thrust_n / t.rotor[0].max_thrust_n;
    ratio_lo = std::min(ratio_lo, ratio);
    ratio_hi = std::max(ratio_hi, ratio);
    EXPECT_NEAR(t.rotor[0].tau_down_s, 1.5 * t.rotor[0].tau_up_s, 1e-15);
    EXPECT_LE(t.rotor[0].thrust_expo, 1.0);
    EXPECT_TRUE(sim::validate(t).empty()) << "trial " << i;
  }
  // §10: inertia 0.008–0.030 kg·m², rotor 2's T_max 0.9–1.1 of rotor 1's.
  EXPECT_GE(lo, 0.008 * (1.0 - 1e-12));
  EXPECT_LT(lo, 0.009);
  EXPECT_LE(hi, 0.030 * (1.0 + 1e-12));
  EXPECT_GT(hi, 0.029);
  EXPECT_GE(ratio_lo, 0.9 * (1.0 - 1e-12));
  EXPECT_LT(ratio_lo, 0.91);
  EXPECT_LE(ratio_hi, 1.1 * (1.0 + 1e-12));
  EXPECT_GT(ratio_hi, 1.09);
}

// What the rig's builder configures: every trial flies the bench's setting, whatever it is.
struct Setting {
  std::string name;
  std::function<void(sim::SimConfig&)> bench;  // a bench with a non-default setting
  std::function<double(const sim::SimConfig&)> value;
};

const std::vector<Setting>& settings() {
  static const std::vector<Setting> table = {
      {"ESC frame rate", [](sim::SimConfig& c) { c.esc.frame_rate_hz = 400.0; },
       [](const sim::SimConfig& c) { return c.esc.frame_rate_hz; }},
      {"pulse quantum", [](sim::SimConfig& c) { c.esc.pulse_quantum_us = 0.305; },
       [](const sim::SimConfig& c) { return c.esc.pulse_quantum_us; }},
      {"DLPF_CFG", [](sim::SimConfig& c) { c.imu.dlpf_cfg = 5; },
       [](const sim::SimConfig& c) { return static_cast<double>(c.imu.dlpf_cfg); }},
      {"complementary alpha", [](sim::SimConfig& c) { c.estimator.alpha = 0.95; },
       [](const sim::SimConfig& c) { return c.estimator.alpha; }},
      {"base pulse", [](sim::SimConfig& c) { c.mapping.base_us[1] = 1290.0; },
       [](const sim::SimConfig& c) { return c.mapping.base_us[1]; }},
      {"authority", [](sim::SimConfig& c) { c.mapping.authority_us = 60.0; },
       [](const sim::SimConfig& c) { return c.mapping.authority_us; }},
  };
  return table;
}

TEST(RandomiseBench, ConfigurationIsTheBenchsInEveryTrial) {
  for (const Setting& s : settings()) {
    const sim::SimConfig bench = randomised(s.bench);
    const double set = s.value(bench);
    ASSERT_NE(set, s.value(sim::SimConfig{})) << s.name << ": the test bench must differ";
    for (int i = 0; i < kTrials; ++i) {
      ASSERT_EQ(s.value(sim::trial_config(bench, i)), set) << s.name << ", trial " << i;
    }
  }
}

TEST(RandomiseBench, PhysicsIsDrawnInEveryTrial) {
  const sim::SimConfig reference = randomised([](sim::SimConfig&) {});
  for (const Draw& d : draws()) {
    double lo = d.drawn(sim::trial_config(reference, 0)), hi = lo;
    for (int i = 1; i < kTrials; ++i) {
      const double v = d.drawn(sim::trial_config(reference, i));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    EXPECT_LT(lo, hi) << d.name << " is never drawn";
  }
}

// The whole resolved configuration, as text: NaN (an unset design value) compares equal there.
std::string drawn(const sim::SimConfig& base, int trial) {
  return sim::resolved_config(sim::trial_config(base, trial)).dump();
}

TEST(RandomiseBench, ATrialsDrawIsReproducible) {
  const sim::SimConfig reference = randomised([](sim::SimConfig&) {});
  for (int i : {0, 7, 49}) EXPECT_TRUE(drawn(reference, i) == drawn(reference, i)) << "trial " << i;
  EXPECT_FALSE(drawn(reference, 0) == drawn(reference, 1));
}

}  // namespace
