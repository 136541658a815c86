// The firmware's TSK against the simulator's: the same model file, the same arithmetic.
//
// The firmware flies models/paper_tsk.toml, generated into firmware/core/models/ by
// `bicopter design --firmware-header`
// (float, PartitionEngine with constant consequents for the rate and integral gains); the
// simulator loads the TOML itself (double, general tsk::Engine with three inputs). Every
// number must match, and so must the two controllers' duties over long random runs: the
// controller-level half of software-in-the-loop parity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "sim/scenario.hpp"
#include "sim/tsk_controller.hpp"

#ifndef BICOPTER_MODELS_DIR
#error "BICOPTER_MODELS_DIR must name the repository's models/ folder"
#endif

namespace fw {
namespace {

sim::TskModel load() {
  return sim::load_tsk_model(std::string(BICOPTER_MODELS_DIR) + "/paper_tsk.toml");
}

TEST(SimParity, DefaultModelIsModelsPaperTsk) {
  const sim::TskModel m = load();
  const TskModel& f = kDefaultModel;
  ASSERT_EQ(m.rules.size(), kTskTerms);
  EXPECT_FLOAT_EQ(f.range_deg, static_cast<float>(m.input_max_deg));
  EXPECT_FLOAT_EQ(-f.range_deg, static_cast<float>(m.input_min_deg));
  EXPECT_FLOAT_EQ(f.rate_filter_s, static_cast<float>(m.rate_filter_s));
  EXPECT_FLOAT_EQ(f.integral_limit_deg_s, static_cast<float>(m.integral_limit_deg_s));
  EXPECT_FLOAT_EQ(f.integral_band_deg, static_cast<float>(m.integral_band_deg));
  for (std::size_t j = 0; j < kTskRotors; ++j) {
    EXPECT_FLOAT_EQ(f.fallback_pct[j], static_cast<float>(m.fallback_duty_pct[j]));
  }
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    const tsk::Term<double>& t = m.rules[i].term;
    const tsk::Term<float> mine = model_term(f, i);
    EXPECT_EQ(mine.shape, t.shape) << m.rules[i].name;
    EXPECT_FLOAT_EQ(mine.a, static_cast<float>(t.a)) << m.rules[i].name;
    EXPECT_FLOAT_EQ(mine.b, static_cast<float>(t.b)) << m.rules[i].name;
    EXPECT_FLOAT_EQ(mine.c, static_cast<float>(t.c)) << m.rules[i].name;
    EXPECT_FLOAT_EQ(mine.d, static_cast<float>(t.d)) << m.rules[i].name;
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      const double* c = m.rules[i].consequent[j];
      const TskRuleConsequent& r = f.rule[i][j];
      EXPECT_FLOAT_EQ(r.offset_pct, static_cast<float>(c[0])) << m.rules[i].name << " rotor " << j;
      EXPECT_FLOAT_EQ(r.error_pct_per_deg, static_cast<float>(c[1])) << m.rules[i].name;
      EXPECT_FLOAT_EQ(r.rate_pct_per_deg_s, static_cast<float>(c[2])) << m.rules[i].name;
      EXPECT_FLOAT_EQ(r.integral_pct_per_deg_s, static_cast<float>(c[3])) << m.rules[i].name;
    }
  }
}

TEST(SimParity, SameDutiesOverLongRandomRuns) {
  sim::Issues issues;
  auto reference = sim::TskController::create(load(), issues);
  ASSERT_TRUE(reference) << (issues.empty() ? "" : issues.front().message);
  control::TskLaw<float, TskEngine> law;
  ASSERT_EQ(configure(law, kDefaultModel), tsk::Status::Ok);

  std::mt19937 rng(2025);
  std::normal_distribution<double> noise(0.0, 0.3);
  double worst = 0.0;
  for (int run = 0; run < 20; ++run) {
    reference->reset();
    law.reset();
    const double amplitude = 1.0 + run;  // from fine tracking to saturating errors
    for (int k = 0; k < 500; ++k) {
      const double t = 0.02 * k;
      const double ref = amplitude * std::sin(0.7 * t) * 3.14159265358979 / 180.0;
      const double meas =
          ref + (amplitude * 0.2 * std::cos(1.3 * t) + noise(rng)) * 3.14159265358979 / 180.0;
      const sim::RotorCommand a = reference->update(ref, meas, 0.02);
      const control::LawOutput<float> b =
          law.update(static_cast<float>(ref), static_cast<float>(meas), 0.02f);
      EXPECT_EQ(b.status, 0);
      worst = std::fmax(worst, std::fabs(a.duty_pct[0] - static_cast<double>(b.duty_pct[0])));
      worst = std::fmax(worst, std::fabs(a.duty_pct[1] - static_cast<double>(b.duty_pct[1])));
    }
  }
  // float against double over 10,000 updates with integral and saturation logic (measured:
  // 0.00075 %, i.e. 0.0003 µs of pulse).
  EXPECT_LT(worst, 0.01) << "max |duty difference| " << worst << " %";
  RecordProperty("max_duty_difference_pct", std::to_string(worst));
}

}  // namespace
}  // namespace fw
