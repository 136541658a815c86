// Trajectory formulas of docs/plant.md §9.
#include <gtest/gtest.h>

#include "sim/trajectory.hpp"
#include "sim/units.hpp"

namespace {

sim::Trajectory one_move(sim::MoveShape shape, double from, double to, double start, double tf) {
  sim::TrajectorySpec s;
  s.initial_rad = from;
  s.moves.push_back({start, to, tf, shape});
  return sim::Trajectory(s);
}

TEST(Trajectory, ParabolicPeakVelocityIsTwoDeltaOverTfAtHalfTime) {
  const auto t = one_move(sim::MoveShape::Parabolic, -10.0, 10.0, 1.0, 1.7);  // units cancel
  EXPECT_NEAR(t.velocity_rad_s(1.0 + 0.85), 2.0 * 20.0 / 1.7, 1e-12);         // 23.53 °/s
  EXPECT_NEAR(t.reference_rad(1.0 + 0.85), 0.0, 1e-12);                       // midpoint
  for (double dt = -0.1; dt <= 0.1; dt += 0.01)
    EXPECT_LE(t.velocity_rad_s(1.85 + dt), 23.53 + 1e-2);
}

TEST(Trajectory, ParabolicPiecesAndEnds) {
  const auto t = one_move(sim::MoveShape::Parabolic, 0.0, 1.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(t.reference_rad(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t.reference_rad(0.5), 2.0 * 0.25 * 0.25);        // 2Δτ²
  EXPECT_DOUBLE_EQ(t.reference_rad(1.5), 1.0 - 2.0 * 0.25 * 0.25);  // θf − 2Δ(1 − τ)²
  EXPECT_DOUBLE_EQ(t.reference_rad(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t.reference_rad(9.0), 1.0);
  EXPECT_NEAR(t.velocity_rad_s(0.5), 4.0 * 0.5 / 4.0, 1e-12);  // 4Δt/tf²
}

TEST(Trajectory, CubicPeakVelocityIsOneAndAHalfDeltaOverTf) {
  const auto t = one_move(sim::MoveShape::Cubic, 0.0, 2.0, 0.0, 1.0);
  EXPECT_NEAR(t.velocity_rad_s(0.5), 1.5 * 2.0 / 1.0, 1e-12);
  EXPECT_NEAR(t.reference_rad(0.5), 1.0, 1e-12);
  EXPECT_NEAR(t.velocity_rad_s(0.001), 0.0, 0.02);  // starts smoothly
}

TEST(Trajectory, StepAndSequenceHoldBetweenMoves) {
  sim::TrajectorySpec s;
  s.initial_rad = 0.0;
  s.moves.push_back({1.0, 0.5, 0.0, sim::MoveShape::Step});
  s.moves.push_back({3.0, -0.5, 2.0, sim::MoveShape::Parabolic});
  const sim::Trajectory t(s);
  EXPECT_DOUBLE_EQ(t.reference_rad(0.99), 0.0);
  EXPECT_DOUBLE_EQ(t.reference_rad(1.0), 0.5);
  EXPECT_DOUBLE_EQ(t.reference_rad(2.9), 0.5);    // hold
  EXPECT_NEAR(t.reference_rad(4.0), 0.0, 1e-12);  // midpoint of the second move
  EXPECT_DOUBLE_EQ(t.reference_rad(10.0), -0.5);
  EXPECT_DOUBLE_EQ(t.last_move_start_s(), 3.0);
  EXPECT_DOUBLE_EQ(t.last_move_from_rad(), 0.5);
}

TEST(Trajectory, OverlappingMovesAreRejected) {
  sim::TrajectorySpec s;
  s.moves.push_back({1.0, 0.1, 2.0, sim::MoveShape::Parabolic});
  s.moves.push_back({2.0, 0.2, 2.0, sim::MoveShape::Parabolic});
  sim::Issues issues;
  sim::validate(s, issues);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "trajectory.move.1.start_s");
}

}  // namespace
