// The joint scan of parameters with a resolution: two delays that trade against each other
// (the signal holds one component delayed by their sum, one by their difference) leave a
// scan of one at a time at a point that matches one component, where moving either delay
// alone only raises the cost; the scan over their joint grid finds both.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fit/least_squares.hpp"

namespace {

constexpr double kSampleS = 0.01;
constexpr double kTrueDelayS[2] = {0.20, 0.07};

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
  const std::vector<double> measured = signal(kTrueDelayS[0], kTrueDelayS[1]);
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
    const fit::LeastSquares f = fit::least_squares(
        priors, stages,
        [&](const std::vector<double>& x) {
          const std::vector<double> y = signal(x[0], x[1]);
          std::vector<double> r(y.size());
          for (std::size_t k = 0; k < y.size(); ++k) r[k] = measured[k] - y[k];
          return r;
        },
        [&](const fit::Step& s) { scanned += s.stage == "scan" ? 1 : 0; });
    EXPECT_EQ(scanned, row.scanned) << "jointly " << row.jointly;
    const bool found = samples(f.minimum.best[0]) == samples(kTrueDelayS[0]) &&
                       samples(f.minimum.best[1]) == samples(kTrueDelayS[1]);
    EXPECT_EQ(found, row.recovers)
        << "jointly " << row.jointly << ": " << f.minimum.best[0] << ", " << f.minimum.best[1];
    if (row.recovers) {
      EXPECT_LT(f.minimum.best_cost, 1e-20);
    }
  }
}

}  // namespace
