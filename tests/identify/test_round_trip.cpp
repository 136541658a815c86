// Identification recovers simulated rigs: logs flown through the SIL firmware on benches drawn
// across the Monte Carlo ranges, noise on. The short run (CI) identifies 3 rigs from 40 s logs;
// the full run (target identify_round_trip_full) 20 rigs from 60 s logs.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "round_trip.hpp"

namespace {

// Tolerances (relative). The full run checks the targets: inertia, stiffness and viscous
// damping within 5 %, the rotor lag within 10 %. The short run's three rigs come out within
// 1.7 % (damping) and 0.9 % (lag), so it checks tighter bounds, with half again as much room.
// The figures of both runs are in docs/identify.md.
struct Tolerances {
  double inertia, stiffness, viscous, lag;
  double mismatch_points;  // percentage points of thrust at the trim
};
constexpr Tolerances kTargets{0.05, 0.05, 0.05, 0.10, 1.0};
constexpr Tolerances kShortRun{0.03, 0.03, 0.03, 0.05, 0.2};

double rel(double fitted, double truth) { return (fitted - truth) / truth; }

void identify_rigs(int rigs, double duration_s, const Tolerances& tol) {
  int failures = 0;
  std::printf(
      "rig  J_err%%  k_err%%  b_err%%  tau_err%%  mismatch(fit/true)%%  delay(fit/true)ms  "
      "coulomb(fit/true)mNm  bias(fit/true)  fit%%(theta,rate)\n");
  for (int i = 0; i < rigs; ++i) {
    const round_trip::Case c = round_trip::record(2026, i, duration_s, ::testing::TempDir());
    const identify::Identification r = identify::identify(c.start, c.log, identify::Options{});
    const round_trip::Truth t = round_trip::truth_of(c, r.trim_pulse_us);
    const sim::SimConfig& f = r.fitted.config;
    const double e_j = rel(f.plant.inertia_kg_m2, t.inertia);
    const double e_k = rel(f.plant.restoring_n_m_per_rad, t.stiffness);
    const double e_b = rel(r.viscous_damping, t.viscous);
    const double e_tau = rel(f.rotor[0].tau_up_s, t.tau_up);
    std::printf(
        "%3d  %+6.2f  %+6.2f  %+6.2f  %+7.2f  %+6.2f/%+6.2f  %5.2f/%5.2f  %5.2f/%5.2f  "
        "%+5.2f/%+5.2f  %5.1f %5.1f\n",
        i, 100 * e_j, 100 * e_k, 100 * e_b, 100 * e_tau, 100 * r.thrust_mismatch, 100 * t.mismatch,
        1e3 * r.fitted.transport_delay_s[0], 1e3 * t.delay_s[0], 1e3 * f.plant.coulomb_torque_n_m,
        1e3 * t.coulomb, f.imu.gyro_bias_dps, t.gyro_bias_dps, r.theta.fit_percent,
        r.rate.fit_percent);
    const int before =
        ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
    EXPECT_LT(std::fabs(e_j), tol.inertia) << "rig " << i;
    EXPECT_LT(std::fabs(e_k), tol.stiffness) << "rig " << i;
    EXPECT_LT(std::fabs(e_b), tol.viscous) << "rig " << i;
    EXPECT_LT(std::fabs(e_tau), tol.lag) << "rig " << i;
    EXPECT_LT(std::fabs(100 * (r.thrust_mismatch - t.mismatch)), tol.mismatch_points)
        << "rig " << i;
    if (::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() >
        before)
      ++failures;
  }
  std::printf("%d of %d rigs outside a tolerance\n", failures, rigs);
}

TEST(RoundTrip, ThreeRigsFromShortLogs) { identify_rigs(3, 40.0, kShortRun); }

TEST(RoundTrip, DISABLED_TwentyRigs) { identify_rigs(20, 60.0, kTargets); }

}  // namespace
