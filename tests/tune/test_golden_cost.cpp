// Golden cost: one evaluation of the PID tuning spec (tuning/pid.toml: five tracking cases, the
// forced-rotor case and a 12-trial Monte Carlo batch) at its start profile and at a point of its
// search space, compared bit for bit with recorded values (recorded again when the plant step
// changed to exact rotor lags, when the command mapping's 40 µs authority replaced the ±20 µs
// window, and when the Monte Carlo took the rig's configuration from the bench instead of
// drawing it).
// The tuner runs its trials without recording traces, so this also checks that metrics-only
// trials give exactly the numbers a recorded trace gives.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "tune/evaluate.hpp"
#include "tune/spec.hpp"

namespace {

const std::string kPidSpec = std::string(BICOPTER_SOURCE_DIR) + "/tuning/pid.toml";

std::string hex(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

struct Point {
  const char* name;
  std::vector<double> x;  ///< empty: the start profile as it is
  double cost, objective, penalty;
};

void PrintTo(const Point& p, std::ostream* os) { *os << p.name; }

class GoldenCost : public testing::TestWithParam<Point> {};

TEST_P(GoldenCost, IsBitIdenticalToTheRecordedValue) {
  const Point& p = GetParam();
  const tune::Spec spec = tune::load_spec(kPidSpec);
  const tune::Evaluator evaluator(spec, 2);
  const tune::Evaluation e =
      p.x.empty() ? evaluator.evaluate_profile(spec.start_profile) : evaluator.evaluate(p.x);
  const std::string got =
      "got {" + hex(e.cost) + ", " + hex(e.objective) + ", " + hex(e.penalty) + "}";
  EXPECT_EQ(e.cost, p.cost) << got;
  EXPECT_EQ(e.objective, p.objective) << got;
  EXPECT_EQ(e.penalty, p.penalty) << got;
}

INSTANTIATE_TEST_SUITE_P(
    PidSpec, GoldenCost,
    testing::Values(
        Point{"start", {}, 0x1.8ef45cd621b19p+6, 0x1.32007295389dcp+5, 0x1.ebe847170ac56p+5},
        Point{"stiff",
              {20.0, 8.0, 2.5, 0.01},
              0x1.395ba666495edp+10,
              0x1.1f430ad8ecce6p+8,
              0x1.e315c7601c567p+9}),
    [](const testing::TestParamInfo<Point>& i) { return i.param.name; });

}  // namespace
