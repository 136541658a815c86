// The paper's e-only controller per candidate: no rate or integral term, designed for the
// candidate bench by the design path reproduce flies (design/bench_design.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "bicopter/diagnostic.hpp"

#include "design/bench_design.hpp"
#include "infer/paper_controller.hpp"
#include "problem.hpp"

namespace {

namespace fs = std::filesystem;

TEST(InferPaperController, IsTheDesignFileWithoutRateOrIntegral) {
  const design::Design paper = infer::paper_form(design::load_design(repository_options().design));
  for (const design::RotorDesign& r : paper.rotor) {
    EXPECT_EQ(r.rate_pct_per_deg_s, 0.0);
    EXPECT_EQ(r.integral_pct_per_deg_s, 0.0);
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

TEST(InferPaperController, IsTheTskDesignedForTheCandidateBench) {
  // The design for a bench is design::design_for_bench (tests/design/test_bench_design.cpp):
  // the controller realises the curve designed for the candidate's rotor mismatch.
  const design::Design paper = infer::paper_form(design::load_design(repository_options().design));
  sim::SimConfig weak;
  weak.rotor[1].max_thrust_n = 0.85 * weak.rotor[0].max_thrust_n;
  const auto c = infer::controller_for(paper, weak);
  ASSERT_NE(c, nullptr);
  EXPECT_STREQ(c->name(), "tsk");
  const sim::TskModel m = design::design_for_bench(paper, weak).model;
  const sim::TskModel file = design::run_design(paper).model;
  ASSERT_EQ(m.rules.size(), file.rules.size());
  // Rotor 2 is steeper than the file's (1.15/1.05), rotor 1 is the file's.
  const std::size_t vlp = m.rules.size() - 1;
  EXPECT_NEAR(m.rules[vlp].consequent[0][0], file.rules[vlp].consequent[0][0], 1e-9);
  EXPECT_LT(m.rules[vlp].consequent[1][0], file.rules[vlp].consequent[1][0]);
}

}  // namespace
