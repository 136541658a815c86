// The scan of parameters with a resolution: a delay that acts on a sample grid gives a cost that
// changes in steps, flat in between, which no local stage can follow; the scan finds its step
// anywhere in the range, and the local stage then fits the continuous parameters from there.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fit/least_squares.hpp"

namespace {

constexpr double kSampleS = 0.01;
constexpr double kTrueDelayS = 0.37, kTrueGain = 1.8;

// A gain and a delay of a pulse train, the delay rounded down to the sample grid.
std::vector<double> delayed(double delay_s, double gain) {
  const auto shift = static_cast<long>(std::floor(delay_s / kSampleS + 1e-9));
  std::vector<double> y;
  for (long k = 0; k < 300; ++k) {
    const long j = k - shift;
    y.push_back(j >= 0 && (j / 25) % 2 == 0 ? gain * std::sin(0.3 * static_cast<double>(j)) : 0.0);
  }
  return y;
}

fit::LeastSquares fit_delay(bool scan, int& scanned) {
  const std::vector<double> measured = delayed(kTrueDelayS, kTrueGain);
  fit::Parameter delay{"delay_s", 0.0, 0.5, false, 0.0, "test prior"};
  delay.resolution = kSampleS;
  const std::vector<fit::Parameter> priors{delay, {"gain", 0.1, 5.0, false, 1.0, "test prior"}};
  fit::Stages stages;
  stages.scan_resolved = scan;
  stages.max_evals = 300;
  stages.xtol_rel = 1e-10;
  scanned = 0;
  return fit::least_squares(
      priors, stages,
      [&](const std::vector<double>& x) {
        const std::vector<double> y = delayed(x[0], x[1]);
        std::vector<double> r(y.size());
        for (std::size_t k = 0; k < y.size(); ++k) r[k] = measured[k] - y[k];
        return r;
      },
      [&](const fit::Step& s) { scanned += s.stage == "scan" ? 1 : 0; });
}

TEST(Scan, FindsAGridDelayAcrossTheRangeThatTheLocalStageCannot) {
  struct Row {
    bool scan;
    bool recovers;
    int scanned;  // the grid: 0, 10 ms, ..., 500 ms
  };
  for (const Row& row : {Row{true, true, 51}, Row{false, false, 0}}) {
    int scanned = 0;
    const fit::LeastSquares f = fit_delay(row.scan, scanned);
    const double delay = f.minimum.best[0], gain = f.minimum.best[1];
    EXPECT_EQ(scanned, row.scanned) << "scan " << row.scan;
    EXPECT_EQ(std::floor(delay / kSampleS + 1e-9) == std::floor(kTrueDelayS / kSampleS),
              row.recovers)
        << "scan " << row.scan << ": delay " << delay;
    if (row.recovers) {
      EXPECT_NEAR(gain, kTrueGain, 1e-6);
      EXPECT_LT(f.minimum.best_cost, 1e-10);
    }
  }
}

}  // namespace
