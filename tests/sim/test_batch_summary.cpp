// Monte Carlo summaries (the paper's Table 7 style: mean and sample standard deviation).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/montecarlo.hpp"

namespace {

TEST(BatchSummary, MeanAndSampleStandardDeviation) {
  std::vector<sim::Metrics> m(4);
  const double rmse[] = {0.2, 0.4, 0.3, 0.5};
  for (std::size_t i = 0; i < 4; ++i) m[i].rmse_deg = rmse[i];
  const sim::Summary s = sim::summarise(m, &sim::Metrics::rmse_deg);
  EXPECT_EQ(s.count, 4);
  EXPECT_NEAR(s.mean, 0.35, 1e-12);
  // Σ(x − mean)² = 0.0225 + 0.0025 + 0.0025 + 0.0225 = 0.05; / (n − 1) = 0.016667
  EXPECT_NEAR(s.std, std::sqrt(0.05 / 3.0), 1e-12);
}

TEST(BatchSummary, UndefinedValuesAreLeftOutAndCounted) {
  std::vector<sim::Metrics> m(3);
  m[0].settling_time_2pct_s = 1.0;
  m[1].settling_time_2pct_s = std::nan("");
  m[2].settling_time_2pct_s = 2.0;
  const sim::Summary s = sim::summarise(m, &sim::Metrics::settling_time_2pct_s);
  EXPECT_EQ(s.count, 2);
  EXPECT_NEAR(s.mean, 1.5, 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(0.5), 1e-12);
}

TEST(BatchSummary, AllUndefinedGivesNaN) {
  std::vector<sim::Metrics> m(2);
  for (auto& x : m) x.overshoot_pct = std::nan("");
  const sim::Summary s = sim::summarise(m, &sim::Metrics::overshoot_pct);
  EXPECT_EQ(s.count, 0);
  EXPECT_TRUE(std::isnan(s.mean));
}

}  // namespace
