// The paper's e-only controller per candidate: no rate or integral term, rotor 1 as drawn, and
// rotor 2's curve compensating the candidate's mismatch (on the reference bench: the file's).
#include <gtest/gtest.h>

#include <filesystem>

#include "bicopter/diagnostic.hpp"

#include "infer/paper_controller.hpp"
#include "problem.hpp"

namespace {

namespace fs = std::filesystem;

TEST(InferPaperController, IsTheDesignFileOnTheReferenceBenchWithoutRateOrIntegral) {
  const design::Design file = design::load_design(repository_options().design);
  const design::Design paper = infer::paper_form(file);
  EXPECT_NEAR(infer::design_thrust_ratio(), 0.95, 1e-12);
  for (const design::RotorDesign& r : paper.rotor) {
    EXPECT_EQ(r.rate_pct_per_deg_s, 0.0);
    EXPECT_EQ(r.integral_pct_per_deg_s, 0.0);
  }
  const design::Design d = infer::design_for(paper, infer::design_thrust_ratio());
  for (int j = 0; j < 2; ++j) {
    const auto& got = d.rotor[j].curve.points();
    const auto& want = file.rotor[j].curve.points();
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i].duty_pct, want[i].duty_pct, 1e-9);
  }
}

TEST(InferPaperController, HasTheCurvesOfTheDesignWithRateAndIntegralTerms) {
  // The e-only design is the TSK design's curves without its rate and integral terms, so the
  // inferred bench does not depend on which of the two files drew them.
  const design::Design e_only = design::load_design(repository_options().design);
  const fs::path root = fs::path(repository_options().design).parent_path();
  const design::Design tsk = design::load_design((root / "paper_tsk.design.toml").string());
  ASSERT_NE(tsk.rotor[0].rate_pct_per_deg_s, 0.0);
  EXPECT_THROW(infer::paper_form(tsk), bicopter::InputError);
  for (int j = 0; j < 2; ++j) {
    const auto& a = e_only.rotor[j].curve.points();
    const auto& b = tsk.rotor[j].curve.points();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].error_deg, b[i].error_deg);
      EXPECT_EQ(a[i].duty_pct, b[i].duty_pct);
    }
  }
  ASSERT_EQ(e_only.header.rules.size(), tsk.header.rules.size());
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
