// The multi-start from the joint scan's basins: where each delay basin has its own optimum of the
// continuous parameters, a scan taken at the start's continuous values ranks a wrong basin best,
// and the local stage from there stays in it (the cost is flat between grid steps); short local
// stages from the scan's best basins find the basin whose optimum is lowest.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "fit/least_squares.hpp"

namespace {

constexpr double kSampleS = 0.01;
constexpr long kTrueShift = 6, kEcho = 10;  // samples

long samples(double s) { return static_cast<long>(std::floor(s / kSampleS + 1e-9)); }

double pulse(long j) {
  return j >= 0 && (j / 25) % 2 == 0 ? std::sin(0.3 * static_cast<double>(j)) : 0.0;
}

// The model: a blend of the pulse train and its echo, both delayed by the grid delay. The data
// are the pulse train alone (blend 1): at the start's blend 0 the echo matches the data best
// delayed kEcho samples too early, so the scan lands there; only the blend fitted in the true
// basin brings the cost to zero.
std::vector<double> model(double delay_s, double blend) {
  std::vector<double> y;
  for (long k = 0; k < 300; ++k) {
    const long j = k - samples(delay_s);
    const double echo = 0.8 * pulse(j + kEcho) + 0.6 * pulse(j);
    y.push_back(blend * pulse(j) + (1.0 - blend) * echo);
  }
  return y;
}

TEST(MultiStart, LeavesTheScansWrongBasinForTheTrueOne) {
  const std::vector<double> measured = model(static_cast<double>(kTrueShift) * kSampleS, 1.0);
  struct Row {
    int scan_starts;
    bool recovers;
  };
  for (const Row& row : {Row{1, false}, Row{3, true}}) {
    fit::Parameter delay{"delay_s", 0.0, 0.3, false, 0.0, "test prior"};
    delay.resolution = kSampleS;
    const std::vector<fit::Parameter> priors{delay, {"blend", -1.0, 2.0, false, 0.0, "test prior"}};
    fit::Stages stages;
    stages.scan_resolved = true;
    stages.scan_jointly = true;
    stages.scan_starts = row.scan_starts;
    stages.hold_resolved = true;
    stages.start_evals = 40;
    stages.max_evals = 200;
    stages.xtol_rel = 1e-10;
    int scan_best = -1, multistarts = 0;
    double scan_cost = std::numeric_limits<double>::infinity();
    const fit::LeastSquares f = fit::least_squares(
        priors, stages,
        [&](const std::vector<double>& x) {
          const std::vector<double> y = model(x[0], x[1]);
          std::vector<double> r(y.size());
          for (std::size_t k = 0; k < y.size(); ++k) r[k] = measured[k] - y[k];
          return r;
        },
        [&](const fit::Step& s) {
          if (s.stage == "scan" && s.cost < scan_cost) {
            scan_cost = s.cost;
            scan_best = static_cast<int>(samples((*s.x)[0]));
          }
          multistarts += s.stage == "multistart" ? 1 : 0;
        });
    // The premise: the scan alone picks the echo's basin.
    EXPECT_EQ(scan_best, kTrueShift + kEcho) << "scan_starts " << row.scan_starts;
    EXPECT_EQ(samples(f.minimum.best[0]) == kTrueShift, row.recovers)
        << "scan_starts " << row.scan_starts << ": delay " << f.minimum.best[0];
    EXPECT_EQ(multistarts > 0, row.scan_starts > 1);
    EXPECT_LE(multistarts, row.scan_starts * stages.start_evals);
    if (row.recovers) {
      EXPECT_NEAR(f.minimum.best[1], 1.0, 1e-6);
      EXPECT_LT(f.minimum.best_cost, 1e-12);
    }
  }
}

TEST(MultiStart, NeedsTheJointScan) {
  const std::vector<fit::Parameter> priors{{"a", 0.0, 1.0, false, 0.5, "test prior"}};
  fit::Stages stages;
  stages.scan_starts = 2;
  stages.scan_resolved = true;
  EXPECT_THROW(fit::minimise(priors, stages, [](const std::vector<double>& x) { return x[0]; }),
               fit::FitError);
  stages.scan_jointly = true;
  stages.scan_starts = 0;
  EXPECT_THROW(fit::minimise(priors, stages, [](const std::vector<double>& x) { return x[0]; }),
               fit::FitError);
}

}  // namespace
