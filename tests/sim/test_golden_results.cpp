// Golden results: every metric and every trace column of several scenarios and controllers,
// compared bit for bit with recorded values (so any change to the arithmetic, however small,
// fails here and has to be explained). Recorded again when the plant step changed to exact
// rotor lags (its differences from RK4 are bounded in test_plant_step_accuracy.cpp), and again
// when the ±20 µs command window became the command mapping with its 40 µs authority, and
// when every trial began to run the calibration phase on a sensor with its true offsets, and
// when the Monte Carlo stopped drawing the rig's configuration (ESC frame rate and pulse quantum,
// DLPF_CFG, the complementary α) and took it from the bench.
// Each row pins the RMSE on the true angle and on the estimate as hex floats, and 64-bit
// FNV-1a fingerprints of all 26 metrics and of the whole trace (trial 0 for a batch).
// A metrics-only trial (no full trace recorded) must give exactly the same metrics.
// On a mismatch the test prints the row it got, in the table's own syntax. The values are those
// of x86-64 (SSE2 arithmetic, Debian 12's libm for sin, cos, atan2, log): another libm, or
// compiling with FMA contraction, changes them, and this test says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "sim/loop.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"
#include "test_disturbances.hpp"

namespace {

class Fingerprint {
 public:
  void add(double v) {
    std::uint64_t bits = 0x7FF8000000000000ull;  // every NaN hashes alike
    if (!std::isnan(v)) std::memcpy(&bits, &v, sizeof bits);
    add_bits(bits);
  }
  void add(const std::vector<double>& v) {
    add_bits(v.size());
    for (const double x : v) add(x);
  }
  void add(const std::vector<int>& v) {
    add_bits(v.size());
    for (const int x : v) add_bits(static_cast<std::uint64_t>(x));
  }
  void add(const sim::Metrics& m) {
    for (const double v :
         {m.rmse_deg, m.iae_deg_s, m.ise_deg2_s, m.itae_deg_s2, m.max_abs_error_deg,
          m.steady_state_error_deg, m.steady_state_error_signed_deg, m.overshoot_pct,
          m.settling_time_2pct_s, m.settling_time_5pct_s, m.rise_time_s, m.max_abs_angle_deg,
          m.final_abs_error_deg})
      add(v);
  }
  void add(const sim::Trace& t) {
    sim::for_each_column(t, [this](const auto& column) { add(column); });
  }
  std::uint64_t value() const { return hash_; }

 private:
  void add_bits(std::uint64_t bits) {
    for (int i = 0; i < 8; ++i) {
      hash_ ^= (bits >> (8 * i)) & 0xFFu;
      hash_ *= 0x100000001B3ull;
    }
  }
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

// What a case must reproduce exactly.
struct Golden {
  double rmse_truth_deg;
  double rmse_estimate_deg;
  std::uint64_t metrics;  ///< fingerprint of truth + estimate metrics of every trial, in order
  std::uint64_t trace;    ///< fingerprint of the trace (trial 0 for a batch)
};

struct Case {
  const char* name;
  const char* scenario;  ///< relative to the source tree
  std::vector<std::string> overrides;
  bool disturbances;  ///< add a torque impulse, a payload step and a sensor dropout
  int trials;         ///< > 0: a Monte Carlo batch of that many trials on 2 threads
  Golden expected;
};

struct Outcome {
  std::vector<sim::Metrics> truth, estimate;
  sim::Trace trace;
};

sim::Scenario load(const Case& c) {
  sim::Scenario s =
      sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/" + c.scenario, c.overrides);
  if (c.disturbances) add_test_disturbances(s.config.disturbance);
  return s;
}

Outcome run(const Case& c) {
  const sim::Scenario s = load(c);
  const std::unique_ptr<sim::Controller> controller = sim::make_controller(s);
  Outcome o;
  if (c.trials > 0) {
    sim::BatchResult b = sim::run_batch(s.config, *controller, c.trials, 2);
    o.truth = b.truth;
    o.estimate = b.estimate;
    o.trace = std::move(b.first.trace);
  } else {
    sim::TrialResult r = sim::run_trial(s.config, *controller);
    o.truth = {r.truth};
    o.estimate = {r.estimate};
    o.trace = std::move(r.trace);
  }
  return o;
}

std::uint64_t metrics_fingerprint(const Outcome& o) {
  Fingerprint f;
  for (std::size_t i = 0; i < o.truth.size(); ++i) {
    f.add(o.truth[i]);
    f.add(o.estimate[i]);
  }
  return f.value();
}

std::string row(const Case& c, const Outcome& o) {
  Fingerprint trace;
  trace.add(o.trace);
  char buf[160];
  std::snprintf(buf, sizeof buf, "{%a, %a, 0x%016llXull, 0x%016llXull}", o.truth[0].rmse_deg,
                o.estimate[0].rmse_deg, static_cast<unsigned long long>(metrics_fingerprint(o)),
                static_cast<unsigned long long>(trace.value()));
  return std::string(c.name) + ": " + buf;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> k = {
      {"step_tsk",
       "scenarios/step_10.toml",
       {},
       false,
       0,
       {0x1.8461ab8ddd8f7p+0, 0x1.8496538ce8de1p+0, 0x7F13E85C1301D3A0ull, 0x086DA86329C205A2ull}},
      {"track_tsk",
       "scenarios/track_10.toml",
       {},
       false,
       0,
       {0x1.2b148e08a0c8dp-1, 0x1.793d981ce6066p-2, 0xE9153866265E80E7ull, 0xAD9F175560F91845ull}},
      {"track_pid",
       "scenarios/track_20.toml",
       {"controller.kind=\"pid\""},
       false,
       0,
       {0x1.c5529712f295dp-1, 0x1.726a5a4f1bdc6p-1, 0xBC3568A5F257DE40ull, 0x7C29C28BA24684B0ull}},
      {"track_lqr",
       "scenarios/track_10.toml",
       {"controller.kind=\"lqr\""},
       false,
       0,
       {0x1.c54b938290877p-2, 0x1.f4b6f3b1c0e15p-3, 0x494C1BBE0066C315ull, 0xA8168262223D8940ull}},
      {"track_state_feedback",
       "scenarios/track_15.toml",
       {"controller.kind=\"state_feedback\""},
       false,
       0,
       {0x1.d6cbf1d0035c6p-2, 0x1.46c26f953f1c5p-2, 0x5F4B5F651668AAB9ull, 0xAAFD390CF39BB627ull}},
      {"track_mamdani",
       "scenarios/track_10.toml",
       {"controller.kind=\"mamdani\""},
       false,
       0,
       {0x1.0339e4794ec2fp-1, 0x1.4a33b7ef818b8p-2, 0x79F0054A058671BEull, 0x53C1E8B3877284DBull}},
      {"robust_tsk",
       "scenarios/robust_rotor2_high.toml",
       {},
       false,
       0,
       {0x1.58ed469c53cffp+2, 0x1.58a19dbdaf1b8p+2, 0xB0B37DC15B2AE949ull, 0xF69C079781FEFC05ull}},
      {"sensors_delay_kalman",
       "scenarios/track_10.toml",
       {"estimator.kind=\"kalman_bias\"", "imu.lever_arm_m=0.03", "loop.compute_delay_s=0.004",
        "imu.dlpf_cfg=5", "esc.frame_rate_hz=333.0", "loop.plant_step_s=0.0005"},
       false,
       0,
       {0x1.4501d0d48cd2ep-1, 0x1.91e9fa4769398p-2, 0x5AE921F4795A8272ull, 0x6B0D24F156036123ull}},
      {"disturbances_pid",
       "scenarios/track_10.toml",
       {"controller.kind=\"pid\""},
       true,
       0,
       {0x1.4bd54414d23fep+0, 0x1.e62051128f419p-1, 0x749567A33F45E8ECull, 0x2A2E41BABA5553A1ull}},
      {"linear_lqr",
       "scenarios/step_10.toml",
       {"controller.kind=\"lqr\"", "plant.model=\"linear\""},
       false,
       0,
       {0x1.7475c0916acb3p+0, 0x1.6f8a09ee7e681p+0, 0x3483F681C2CB8F6Eull, 0xA28AE96B55654DE7ull}},
      {"monte_carlo_tsk",
       "scenarios/mc_track_10.toml",
       {"montecarlo.trials=6"},
       false,
       6,
       {0x1.0610a24f98545p-1, 0x1.229d6f96cf095p-1, 0x12569992028428EAull, 0xB96F0EFAA1C92D8Aull}},
  };
  return k;
}

// Single trials only: in a batch, trials 1..n−1 already run metrics-only, and the batch's
// fingerprint covers them.
std::vector<Case> single_trial_cases() {
  std::vector<Case> out;
  for (const Case& c : cases())
    if (c.trials == 0) out.push_back(c);
  return out;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class GoldenResults : public testing::TestWithParam<Case> {};
class GoldenMetricsOnly : public testing::TestWithParam<Case> {};

TEST_P(GoldenResults, AreBitIdenticalToTheRecordedValues) {
  const Case& c = GetParam();
  const Outcome o = run(c);
  Fingerprint trace;
  trace.add(o.trace);
  const bool same = o.truth[0].rmse_deg == c.expected.rmse_truth_deg &&
                    o.estimate[0].rmse_deg == c.expected.rmse_estimate_deg &&
                    metrics_fingerprint(o) == c.expected.metrics &&
                    trace.value() == c.expected.trace;
  EXPECT_TRUE(same) << "got " << row(c, o);
}

// Metrics-only trials, run back to back into one reused result (as a Monte Carlo worker does),
// give the metrics of the full trace exactly.
TEST_P(GoldenMetricsOnly, TrialsGiveTheSameMetrics) {
  const Case& c = GetParam();
  const sim::Scenario s = load(c);
  const std::unique_ptr<sim::Controller> controller = sim::make_controller(s);
  sim::TrialResult reused;
  for (int pass = 0; pass < 2; ++pass) {
    sim::run_trial(s.config, *controller, sim::Recording::MetricsOnly, reused);
    Outcome o;
    o.truth = {reused.truth};
    o.estimate = {reused.estimate};
    EXPECT_EQ(metrics_fingerprint(o), c.expected.metrics) << "pass " << pass;
    EXPECT_TRUE(reused.trace.rate_deg_s.empty());  // the full columns are not recorded
  }
}

std::string case_name(const testing::TestParamInfo<Case>& i) { return i.param.name; }

INSTANTIATE_TEST_SUITE_P(Scenarios, GoldenResults, testing::ValuesIn(cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Scenarios, GoldenMetricsOnly, testing::ValuesIn(single_trial_cases()),
                         case_name);

}  // namespace
