// The control-curve fits: hand-computed local consequents, exact reproduction of linear curves,
// and the least-squares gap never above the local rule's (shipped design and random designs).
#include <gtest/gtest.h>

#include <random>

#include "bicopter/diagnostic.hpp"
#include "design/design.hpp"

namespace {

using design::ControlCurve;
using design::CurvePoint;

design::Design partition(const std::vector<double>& centres, std::vector<CurvePoint> curve) {
  design::Design d;
  d.file = "test";
  d.header.input_min_deg = centres.front() - 5.0;
  d.header.input_max_deg = centres.back() + 5.0;
  d.grid_step_deg = 0.01;
  const std::size_t n = centres.size();
  for (std::size_t i = 0; i < n; ++i) {
    sim::TskRule r;
    r.name = "T" + std::to_string(i);
    if (i == 0) {
      r.term = tsk::left_shoulder(centres[0], centres[1]);
    } else if (i + 1 == n) {
      r.term = tsk::right_shoulder(centres[n - 2], centres[n - 1]);
    } else {
      r.term = tsk::triangle(centres[i - 1], centres[i], centres[i + 1]);
    }
    d.header.rules.push_back(r);
  }
  d.rotor[0].curve = ControlCurve(curve);
  for (CurvePoint& p : curve) p.duty_pct = 100.0 - p.duty_pct;
  d.rotor[1].curve = ControlCurve(curve);
  return d;
}

TEST(DesignFit, LocalRuleByHand) {
  // Terms: shoulder ≤ −1, triangle (−1, 0, 2), shoulder ≥ 2. Curve: 10 → 50 → 90 at −1, 0, 2,
  // flat outside. Triangle: slope over [−1, 2] = (90 − 10)/3, through (0, 50).
  const design::Design d = partition({-1.0, 0.0, 2.0}, {{-1.0, 10.0}, {0.0, 50.0}, {2.0, 90.0}});
  const design::DesignResult r = design::run_design(d);
  const auto& mid = r.local_model.rules[1].consequent[0];
  EXPECT_DOUBLE_EQ(mid[1], 80.0 / 3.0);
  EXPECT_DOUBLE_EQ(mid[0], 50.0);
  // Left shoulder's plateau [−6, −1] where the curve is flat at 10: the line u = 10.
  EXPECT_NEAR(r.local_model.rules[0].consequent[0][1], 0.0, 1e-12);
  EXPECT_NEAR(r.local_model.rules[0].consequent[0][0], 10.0, 1e-12);
  // Rotor 2 is the mirrored curve: slope negated, through (0, 50).
  EXPECT_DOUBLE_EQ(r.local_model.rules[1].consequent[1][1], -80.0 / 3.0);
}

TEST(DesignFit, LinearCurveIsReproducedExactlyByBothFits) {
  const design::Design d =
      partition({-3.0, -1.0, -0.5, 0.0, 0.5, 1.0, 3.0}, {{-8.0, -30.0}, {8.0, 130.0}});
  const design::DesignResult r = design::run_design(d);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(r.local_gap[j].max_pct, 1e-9);
    EXPECT_LT(r.least_squares_gap[j].max_pct, 1e-6);
  }
  EXPECT_NEAR(design::realised(r.model, 0, 0.3), 50.0 + 10.0 * 0.3, 1e-6);
}

TEST(DesignFit, LeastSquaresNeverWorseThanLocalOnRandomDesigns) {
  std::mt19937 rng(20250759);
  std::uniform_real_distribution<double> gap(0.1, 3.0);
  std::uniform_real_distribution<double> duty(-50.0, 150.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> centres{0.0};
    const int n = 3 + trial % 13;
    for (int i = 1; i < n; ++i) centres.push_back(centres.back() + gap(rng));
    std::vector<CurvePoint> curve;
    double e = centres.front() - 4.0;
    for (int i = 0; i < 2 + trial % 9; ++i) {
      curve.push_back({e, duty(rng)});
      e += gap(rng) * 2.0;
    }
    design::Design d = partition(centres, curve);
    d.grid_step_deg = 0.02;
    const design::DesignResult r = design::run_design(d);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(r.least_squares_gap[j].rms_pct, r.local_gap[j].rms_pct * (1.0 + 1e-9) + 1e-12)
          << "trial " << trial << " rotor " << j;
    }
  }
}

TEST(DesignFit, UncoveredLayoutIsAnInputError) {
  design::Design d = partition({-1.0, 0.0, 1.0}, {{-1.0, 0.0}, {1.0, 100.0}});
  d.header.rules[1].term = tsk::triangle(-0.2, 0.0, 0.2);  // a hole on each side of zero
  d.header.rules[0].term = tsk::left_shoulder(-1.0, -0.5);
  d.header.rules[2].term = tsk::right_shoulder(0.5, 1.0);
  try {
    design::run_design(d);
    FAIL() << "expected InputError";
  } catch (const bicopter::InputError& e) {
    EXPECT_NE(e.diagnostics().front().message.find("no term covers e = -0.5"), std::string::npos)
        << e.diagnostics().front().message;
  }
}

}  // namespace
