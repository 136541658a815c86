// The inference recovers a known bench from figures simulated on that bench, and on the paper's
// figures it lowers the cost and keeps every parameter inside its prior.
#include <gtest/gtest.h>

#include <cmath>

#include "infer/infer.hpp"
#include "problem.hpp"

namespace {

TEST(InferRecovery, FindsTheDampingOverAuthorityOfABenchFromItsOwnFigures) {
  infer::Options o = repository_options();
  infer::Problem p = infer::load_problem(o);
  // Two unknowns free, the rest at the reference bench's values.
  std::vector<infer::Unknown> two;
  for (const infer::Unknown& u : p.unknowns)
    if (u.prior.name == "plant.bearing_damping_n_m_s_per_rad" ||
        u.prior.name == "command_mapping.authority_us")
      two.push_back(u);
  ASSERT_EQ(two.size(), 2u);
  p.unknowns = two;
  const std::vector<double> known = {0.05, 70.0};
  const std::vector<infer::Figure> figures =
      infer::simulate(p, known, {infer::Role::Calibration}, o.threads);
  for (std::size_t i = 0; i < p.figures.size(); ++i)
    if (p.figures[i].role == infer::Role::Calibration) p.figures[i].target = figures[i].got;
  EXPECT_GT(std::fabs(p.figures[0].target), 0.0);

  o.budget = 150;
  const infer::Inference r = infer::infer(p, o);
  EXPECT_LT(r.best_cost, 1e-3 * r.fit.minimum.start_cost);
  // The figures pin the damping relative to the loop gain (the authority) far better than either:
  // along that ridge the cost barely moves (docs/infer.md, "What the figures pin down").
  const double ratio = r.fit.minimum.best[0] / r.fit.minimum.best[1];
  EXPECT_NEAR(ratio, known[0] / known[1], 0.12 * known[0] / known[1]);
  EXPECT_GT(r.fit.minimum.best[0], 0.5 * known[0]);
  EXPECT_LT(r.fit.minimum.best[0], 2.0 * known[0]);
  EXPECT_NEAR(r.bench.mapping.authority_us, r.fit.minimum.best[1], 1e-12);
}

TEST(InferRecovery, OnThePaperLowersTheCostAndStaysInsideEveryPrior) {
  infer::Options o = repository_options();
  o.budget = 8;
  const infer::Problem p = infer::load_problem(o);
  const infer::Inference r = infer::infer(p, o);
  EXPECT_LT(r.best_cost, r.fit.minimum.start_cost);
  ASSERT_EQ(r.fit.minimum.best.size(), p.unknowns.size());
  for (std::size_t j = 0; j < p.unknowns.size(); ++j) {
    const infer::Unknown& u = p.unknowns[j];
    EXPECT_GE(u.value(r.bench), u.prior.lower) << u.prior.name;
    EXPECT_LE(u.value(r.bench), u.prior.upper) << u.prior.name;
    EXPECT_NEAR(u.value(r.bench), r.fit.minimum.best[j], 1e-9 * u.prior.upper) << u.prior.name;
  }
  ASSERT_EQ(r.profile.size(), p.unknowns.size());
  for (const infer::Figure& f : r.figures) EXPECT_TRUE(std::isfinite(f.residual())) << f.metric;
}

}  // namespace
