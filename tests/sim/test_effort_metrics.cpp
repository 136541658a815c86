// The control-effort metrics (sim/metrics.hpp, compute_effort) against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/metrics.hpp"

namespace {

TEST(EffortMetrics, VariationRmsAndChatterSkipForcedSamples) {
  // Sample 3 is forced: the steps 2→3 and 3→4 and sample 3 itself are left out.
  const std::vector<double> u1 = {50, 52, 49, 90, 51}, u2 = {50, 48, 50, 10, 50};
  sim::Metrics m;
  sim::compute_effort(u1, u2, {0, 0, 0, 1, 0}, 0.02, m);
  EXPECT_DOUBLE_EQ(m.effort_variation_pct, (2.0 + 2.0) + (3.0 + 2.0));
  // d = u1 − u2 = 0, 4, −1, (80), 1
  EXPECT_DOUBLE_EQ(m.effort_rms_pct, std::sqrt((0.0 + 16.0 + 1.0 + 1.0) / 4.0));
  EXPECT_DOUBLE_EQ(m.effort_delta_rms_pct, std::sqrt((16.0 + 25.0) / 2.0));
}

struct SineCase {
  double frequency_hz;
  double low, high;  // bounds on the share of power above 5 Hz [%]
};

TEST(EffortMetrics, HighBandShareSeparatesSlowMovesFromChatter) {
  const SineCase cases[] = {
      {0.5, 0.0, 1.0},      // a tracking move: nothing above 5 Hz
      {2.0, 0.0, 1.0},      // within the loop's bandwidth
      {10.0, 99.0, 100.0},  // rotor chatter
      {20.0, 99.0, 100.0},
  };
  for (const SineCase& c : cases) {
    std::vector<double> u1, u2;
    for (int k = 0; k < 450; ++k) {  // 9 s at 50 Hz
      const double d = 10.0 * std::sin(2.0 * 3.14159265358979323846 * c.frequency_hz * 0.02 * k);
      u1.push_back(50.0 + 0.5 * d);
      u2.push_back(50.0 - 0.5 * d);
    }
    sim::Metrics m;
    sim::compute_effort(u1, u2, {}, 0.02, m);
    EXPECT_GE(m.effort_hf_pct, c.low) << c.frequency_hz << " Hz";
    EXPECT_LE(m.effort_hf_pct, c.high) << c.frequency_hz << " Hz";
    EXPECT_NEAR(m.effort_rms_pct, 10.0 / std::sqrt(2.0), 0.05) << c.frequency_hz << " Hz";
  }
}

TEST(EffortMetrics, ConstantCommandHasNoEffort) {
  sim::Metrics m;
  sim::compute_effort(std::vector<double>(100, 60.0), std::vector<double>(100, 40.0), {}, 0.02, m);
  EXPECT_DOUBLE_EQ(m.effort_variation_pct, 0.0);
  EXPECT_DOUBLE_EQ(m.effort_rms_pct, 20.0);
  EXPECT_DOUBLE_EQ(m.effort_delta_rms_pct, 0.0);
  EXPECT_DOUBLE_EQ(m.effort_hf_pct, 0.0);
}

}  // namespace
