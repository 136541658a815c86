// The control-surface design of the two-input TSK: hand-computed local planes, exact
// reproduction of a plane, the least-squares gap never above the local rule's, the FLL model's
// layout, and the shipped design.
#include <gtest/gtest.h>

#include <cmath>

#include "bicopter/diagnostic.hpp"
#include "design/surface.hpp"
#include "sim/tsk2_controller.hpp"

namespace {

using design::ControlCurve;
using design::CurvePoint;

std::vector<sim::TskRule> peaks(const std::vector<double>& c) {
  std::vector<sim::TskRule> out;
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    sim::TskRule r;
    r.name = "T" + std::to_string(i);
    r.term = i == 0       ? tsk::left_shoulder(c[0], c[1])
             : i + 1 == n ? tsk::right_shoulder(c[n - 2], c[n - 1])
                          : tsk::triangle(c[i - 1], c[i], c[i + 1]);
    out.push_back(r);
  }
  return out;
}

// e partition at −2, 0, 2 on [−4, 4]; ė partition at −50, 0, 50 on [−100, 100].
design::Design grid(std::vector<CurvePoint> curve, std::vector<CurvePoint> rate_curve) {
  design::Design d;
  d.file = "test";
  d.header.input_min_deg = -4.0;
  d.header.input_max_deg = 4.0;
  d.header.rules = peaks({-2.0, 0.0, 2.0});
  d.rate_terms = peaks({-50.0, 0.0, 50.0});
  d.rate_min_deg_s = -100.0;
  d.rate_max_deg_s = 100.0;
  d.grid_step_deg = 0.05;
  d.grid_step_deg_s = 2.0;
  d.rotor[0].curve = ControlCurve(curve);
  d.rotor[0].rate_curve = ControlCurve(rate_curve);
  for (CurvePoint& p : curve) p.duty_pct = 100.0 - p.duty_pct;
  for (CurvePoint& p : rate_curve) p.duty_pct = -p.duty_pct;
  d.rotor[1].curve = ControlCurve(curve);
  d.rotor[1].rate_curve = ControlCurve(rate_curve);
  d.rotor[0].integral_pct_per_deg_s = 3.0;
  d.rotor[1].integral_pct_per_deg_s = -3.0;
  return d;
}

TEST(SurfaceDesign, LocalPlanesByHand) {
  // Along e: 20 → 50 → 90 at −2, 0, 2 (flat outside); along ė: −30 → 0 → 10 at −50, 0, 50.
  const design::Design d =
      grid({{-2.0, 20.0}, {0.0, 50.0}, {2.0, 90.0}}, {{-50.0, -30.0}, {0.0, 0.0}, {50.0, 10.0}});
  const design::SurfaceResult r = design::run_surface_design(d);
  ASSERT_EQ(r.local_model.rules.size(), 9u);
  // Rule (1, 1): the centre triangles; slopes over their supports, (90 − 20)/4 and
  // (10 − (−30))/100, through the surface's 50 % at (0, 0).
  const design::SurfaceRule& centre = r.local_model.rules[1 * 3 + 1];
  EXPECT_EQ(centre.error_term, 1u);
  EXPECT_EQ(centre.rate_term, 1u);
  EXPECT_DOUBLE_EQ(centre.consequent[0][1], 70.0 / 4.0);
  EXPECT_DOUBLE_EQ(centre.consequent[0][2], 40.0 / 100.0);
  EXPECT_DOUBLE_EQ(centre.consequent[0][0], 50.0);
  EXPECT_DOUBLE_EQ(centre.consequent[0][3], 3.0);
  // Rule (2, 0): the right e shoulder (plateau [2, 4], flat at 90) and the left ė shoulder
  // (plateau [−100, −50], flat at −30): the constant plane 60.
  const design::SurfaceRule& corner = r.local_model.rules[2 * 3 + 0];
  EXPECT_NEAR(corner.consequent[0][1], 0.0, 1e-12);
  EXPECT_NEAR(corner.consequent[0][2], 0.0, 1e-12);
  EXPECT_NEAR(corner.consequent[0][0], 60.0, 1e-12);
  // Rotor 2 mirrors rotor 1 around 50 % and 0.
  EXPECT_DOUBLE_EQ(centre.consequent[1][1], -70.0 / 4.0);
  EXPECT_DOUBLE_EQ(centre.consequent[1][2], -40.0 / 100.0);
}

TEST(SurfaceDesign, APlaneIsReproducedExactlyByBothFits) {
  const design::Design d =
      grid({{-4.0, 10.0}, {4.0, 90.0}}, {{-100.0, -40.0}, {100.0, 40.0}});  // 50 + 10e + 0.4ė
  const design::SurfaceResult r = design::run_surface_design(d);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(r.local_gap[j].max_pct, 1e-9) << "rotor " << j + 1;
    EXPECT_LT(r.least_squares_gap[j].max_pct, 1e-6) << "rotor " << j + 1;
  }
  EXPECT_NEAR(design::realised(r.model, 0, 1.3, -27.0), 50.0 + 13.0 - 10.8, 1e-6);
  EXPECT_NEAR(design::realised(r.model, 1, 1.3, -27.0), 50.0 - 13.0 + 10.8, 1e-6);
}

TEST(SurfaceDesign, LeastSquaresNeverLeavesALargerGapThanTheLocalRule) {
  // Kinks between the terms' peaks, which planes on a 3 × 3 grid cannot follow exactly.
  const design::Design d =
      grid({{-4.0, 5.0}, {-1.0, 30.0}, {-0.3, 47.0}, {0.3, 53.0}, {1.0, 70.0}, {4.0, 95.0}},
           {{-100.0, -30.0}, {-20.0, -25.0}, {0.0, 0.0}, {20.0, 25.0}, {100.0, 30.0}});
  const design::SurfaceResult r = design::run_surface_design(d);
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(r.local_gap[j].rms_pct, 0.5) << "rotor " << j + 1;
    EXPECT_LT(r.least_squares_gap[j].rms_pct, r.local_gap[j].rms_pct) << "rotor " << j + 1;
  }
}

TEST(SurfaceDesign, TheFuzzyModelIsAGridTheTwoInputControllerFlies) {
  const design::Design d =
      grid({{-2.0, 20.0}, {0.0, 50.0}, {2.0, 90.0}}, {{-50.0, -30.0}, {0.0, 0.0}, {50.0, 10.0}});
  const design::SurfaceResult r = design::run_surface_design(d);
  const bicopter::interop::Model m = design::to_fuzzy_model(r.model);
  ASSERT_EQ(m.inputs.size(), 3u);
  EXPECT_EQ(m.inputs[1].name, "de");
  EXPECT_TRUE(m.inputs[1].lock_range);
  EXPECT_EQ(m.inputs[1].max, 100.0);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].conjunction, "AlgebraicProduct");
  EXPECT_EQ(m.blocks[0].rules.size(), 9u);
  // The engine the simulator builds from it realises the designed model's surface.
  sim::Issues issues;
  sim::Tsk2Engine engine;
  ASSERT_TRUE(sim::build_tsk2_engine(m, engine, issues)) << issues.front().message;
  for (double e : {-3.0, -0.7, 0.0, 1.1, 2.5}) {
    for (double de : {-80.0, -12.0, 0.0, 33.0}) {
      const double in[3] = {e, de, 0.0};
      double out[2];
      ASSERT_EQ(engine.evaluate(in, out), tsk::Status::Ok);
      EXPECT_NEAR(out[0], design::realised(r.model, 0, e, de), 1e-12) << e << ", " << de;
      EXPECT_NEAR(out[1], design::realised(r.model, 1, e, de), 1e-12) << e << ", " << de;
    }
  }
}

TEST(SurfaceDesign, ShippedDesignFitsItsSurfaceClosely) {
  const design::Design d =
      design::load_design(std::string(BICOPTER_SOURCE_DIR) + "/models/tsk2.design.toml");
  ASSERT_TRUE(d.two_input());
  EXPECT_EQ(d.header.rules.size(), 7u);
  EXPECT_EQ(d.rate_terms.size(), 5u);
  const design::SurfaceResult r = design::run_surface_design(d);
  EXPECT_EQ(r.model.rules.size(), 35u);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(r.least_squares_gap[j].rms_pct, r.local_gap[j].rms_pct) << "rotor " << j + 1;
    // The paper's curve has kinks at ±0.5, ±1.5 and ±6°, between this layout's peaks.
    EXPECT_LT(r.least_squares_gap[j].rms_pct, 2.0) << "rotor " << j + 1;
  }
}

}  // namespace
