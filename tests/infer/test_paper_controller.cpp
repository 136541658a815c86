// The paper's e-only controller per candidate: no rate or integral term, rotor 1 as drawn, and
// rotor 2's curve compensating the candidate's mismatch (on the reference bench: the file's).
#include <gtest/gtest.h>

#include "infer/paper_controller.hpp"
#include "problem.hpp"

namespace {

TEST(InferPaperController, IsTheDesignFileOnTheReferenceBenchWithoutRateOrIntegral) {
  const design::Design file = design::load_design(repository_options().design);
  const design::Design paper = infer::paper_form(file);
  EXPECT_NEAR(infer::design_thrust_ratio(), 0.95, 1e-12);
  for (const design::RotorDesign& r : paper.rotor) {
    EXPECT_EQ(r.rate_pct_per_deg_s, 0.0);
    EXPECT_EQ(r.integral_pct_per_deg_s, 0.0);
  }
  ASSERT_NE(file.rotor[0].rate_pct_per_deg_s, 0.0);  // the file's own design has them
  const design::Design d = infer::design_for(paper, infer::design_thrust_ratio());
  for (int j = 0; j < 2; ++j) {
    const auto& got = d.rotor[j].curve.points();
    const auto& want = file.rotor[j].curve.points();
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i].duty_pct, want[i].duty_pct, 1e-9);
  }
}

TEST(InferPaperController, SteepensRotorTwoForAWeakerRotorTwo) {
  const design::Design paper = infer::paper_form(design::load_design(repository_options().design));
  const design::Design weak = infer::design_for(paper, 0.85);
  const design::Design strong = infer::design_for(paper, 1.10);
  // 10° of error: the file's rotor 2 is 70.0875 % below 50 at the 0.95 ratio.
  EXPECT_NEAR(50.0 - weak.rotor[1].curve.value(10.0), 70.0875 * 1.15 / 1.05, 1e-9);
  EXPECT_NEAR(50.0 - strong.rotor[1].curve.value(10.0), 70.0875 * 0.90 / 1.05, 1e-9);
  EXPECT_NEAR(weak.rotor[0].curve.value(10.0), paper.rotor[0].curve.value(10.0), 1e-12);
  // The designed controller is the TSK with the realised curve of the scaled design.
  const auto c = infer::controller_for(paper, 0.85);
  ASSERT_NE(c, nullptr);
  EXPECT_STREQ(c->name(), "tsk");
}

}  // namespace
