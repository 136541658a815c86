// The scan of parameters with a resolution: a delay that acts on a sample grid gives a cost that
// changes in steps, flat in between, which no local stage can follow; the scan finds its step
// anywhere in the range, and the local stage then fits the continuous parameters from there.
// Resolved parameters that trade against each other are scanned jointly.
#include <cmath>
#include <functional>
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

// Fits `model` to `measured`, counting the scan's evaluations.
fit::LeastSquares fit_signal(
    const std::vector<fit::Parameter>& priors, const fit::Stages& stages,
    const std::vector<double>& measured,
    const std::function<std::vector<double>(const std::vector<double>&)>& model, int& scanned) {
  scanned = 0;
  return fit::least_squares(
      priors, stages,
      [&](const std::vector<double>& x) {
        const std::vector<double> y = model(x);
        std::vector<double> r(y.size());
        for (std::size_t k = 0; k < y.size(); ++k) r[k] = measured[k] - y[k];
        return r;
      },
      [&](const fit::Step& s) { scanned += s.stage == "scan" ? 1 : 0; });
}

fit::LeastSquares fit_delay(bool scan, int& scanned) {
  fit::Parameter delay{"delay_s", 0.0, 0.5, false, 0.0, "test prior"};
  delay.resolution = kSampleS;
  const std::vector<fit::Parameter> priors{delay, {"gain", 0.1, 5.0, false, 1.0, "test prior"}};
  fit::Stages stages;
  stages.scan_resolved = scan;
  stages.max_evals = 300;
  stages.xtol_rel = 1e-10;
  return fit_signal(
      priors, stages, delayed(kTrueDelayS, kTrueGain),
      [](const std::vector<double>& x) { return delayed(x[0], x[1]); }, scanned);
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

// The joint scan: two delays that trade against each other (the signal holds one component
// delayed by their sum, one by their difference) leave a scan of one at a time at a point that
// matches one component, where moving either delay alone only raises the cost; the scan over
// their joint grid finds both.
constexpr double kTrueDelaysS[2] = {0.20, 0.07};

std::vector<double> burst(long shift, double frequency) {
  std::vector<double> y;
  for (long k = 0; k < 300; ++k) {
    const long j = k - shift;
    y.push_back(j >= 0 && (j / 25) % 2 == 0 ? std::sin(frequency * static_cast<double>(j)) : 0.0);
  }
  return y;
}

long samples(double s) { return static_cast<long>(std::floor(s / kSampleS + 1e-9)); }

// One burst delayed by the sum of the delays, one (of another frequency) by their difference.
std::vector<double> signal(double d1, double d2) {
  std::vector<double> y = burst(samples(d1) + samples(d2), 0.3);
  const std::vector<double> b = burst(samples(d1) - samples(d2), 0.7);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] += b[k];
  return y;
}

TEST(JointScan, FindsTwoDelaysThatTradeAgainstEachOther) {
  const std::vector<double> measured = signal(kTrueDelaysS[0], kTrueDelaysS[1]);
  struct Row {
    bool jointly;
    bool recovers;
    int scanned;
  };
  for (const Row& row : {Row{true, true, 31 * 31}, Row{false, false, 2 * 31}}) {
    std::vector<fit::Parameter> priors;
    for (const char* name : {"d1", "d2"}) {
      fit::Parameter d{name, 0.0, 0.3, false, 0.0, "test prior"};
      d.resolution = kSampleS;
      priors.push_back(d);
    }
    fit::Stages stages;
    stages.scan_resolved = true;
    stages.scan_jointly = row.jointly;
    stages.max_evals = 0;
    int scanned = 0;
    const fit::LeastSquares f = fit_signal(
        priors, stages, measured, [](const std::vector<double>& x) { return signal(x[0], x[1]); },
        scanned);
    EXPECT_EQ(scanned, row.scanned) << "jointly " << row.jointly;
    const bool found = samples(f.minimum.best[0]) == samples(kTrueDelaysS[0]) &&
                       samples(f.minimum.best[1]) == samples(kTrueDelaysS[1]);
    EXPECT_EQ(found, row.recovers)
        << "jointly " << row.jointly << ": " << f.minimum.best[0] << ", " << f.minimum.best[1];
    if (row.recovers) {
      EXPECT_LT(f.minimum.best_cost, 1e-20);
    }
  }
}

}  // namespace
