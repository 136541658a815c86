// The Monte Carlo draws around the bench it is given (docs/plant.md §10): on the reference bench
// exactly §10's ranges, on any other bench the same relative spread around that bench's values.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sim/config.hpp"
#include "sim/montecarlo.hpp"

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

}  // namespace
