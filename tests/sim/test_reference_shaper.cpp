// The reference shaper (control/reference_shaper.hpp): a step becomes the time-optimal move, a
// trajectory within the limits passes bit for bit, and U = 0 is the identity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control/reference_shaper.hpp"
#include "sim/trajectory.hpp"

namespace {

constexpr double kT = 0.02;  // the simulator's control period [s]

control::ReferenceShaper<double> shaper(double max_rate, double max_accel) {
  control::ReferenceShaper<double> s;
  s.set_limits(max_rate, max_accel);
  return s;
}

struct Flown {
  std::vector<double> q, rate, accel;
};

// A step of `delta` at the second sample, flown for `seconds`.
Flown step(control::ReferenceShaper<double> s, double delta, double seconds) {
  Flown f;
  for (int k = 0; k * kT < seconds; ++k) {
    f.q.push_back(s.next(k == 0 ? 0.0 : delta, kT));
    f.rate.push_back(s.rate());
    f.accel.push_back(s.accel());
  }
  return f;
}

TEST(ReferenceShaper, OffIsTheIdentity) {
  control::ReferenceShaper<double> s = shaper(47.1, 0.0);
  EXPECT_FALSE(s.enabled());
  const double r[] = {0.0, 10.0, 10.0, -3.5, 1e6, 0.25};
  for (double x : r) EXPECT_EQ(s.next(x, kT), x);
}

TEST(ReferenceShaper, StepBecomesTheTimeOptimalMove) {
  // 10° at U = 55.4 °/s²: accelerate for √(Δ/U) = 0.425 s to √(Δ·U) = 23.5 °/s, brake as long.
  const double delta = 10.0, u = 55.4;
  const Flown f = step(shaper(47.1, u), delta, 2.0);
  std::size_t peak = 0;
  for (std::size_t k = 0; k < f.q.size(); ++k) {
    EXPECT_LE(std::fabs(f.accel[k]), u * (1.0 + 1e-12)) << k;
    EXPECT_LE(f.q[k], delta) << k;  // never past the target
    if (f.rate[k] > f.rate[peak]) peak = k;
  }
  EXPECT_NEAR(f.rate[peak], std::sqrt(delta * u), u * kT);  // 23.54 °/s, within one sample's Δv
  EXPECT_NEAR(static_cast<double>(peak) * kT, std::sqrt(delta / u), 2 * kT);  // 0.425 s
  // At the target, at rest, within two samples of the continuous time-optimal 2√(Δ/U) = 0.85 s.
  std::size_t arrived = f.q.size();
  for (std::size_t k = f.q.size(); k-- > 0 && f.q[k] == delta;) arrived = k;
  EXPECT_NEAR(static_cast<double>(arrived) * kT, 2.0 * std::sqrt(delta / u), 3 * kT);
  EXPECT_EQ(f.rate.back(), 0.0);
}

TEST(ReferenceShaper, RateBoundCapsTheCruise) {
  // 40° at 55.4 °/s² would peak at 47 °/s; with V = 20 °/s the move cruises at 20.
  const Flown f = step(shaper(20.0, 55.4), 40.0, 4.0);
  double top = 0.0;
  for (double v : f.rate) top = std::max(top, v);
  EXPECT_LE(top, 20.0 + 1e-9);
  EXPECT_GE(top, 20.0 - 55.4 * kT);
  EXPECT_EQ(f.q.back(), 40.0);
}

// track_20 sampled as the loop does: -20° → 20° parabolic over 1.7 s from t = 1 s.
std::vector<double> track_20() {
  sim::TrajectorySpec spec;
  spec.initial_rad = -20.0;  // in degrees here: the shape is unit-free
  spec.moves.push_back({1.0, 20.0, 1.7, sim::MoveShape::Parabolic});
  const sim::Trajectory t(spec);
  std::vector<double> r;
  for (int k = 0; k * kT < 4.0; ++k) r.push_back(t.reference_rad(k * kT));
  return r;
}

TEST(ReferenceShaper, FeasibleTrajectoryPassesBitForBit) {
  // Its acceleration 4·40/1.7² = 55.36 °/s² and rate 47.06 °/s are within the limits.
  control::ReferenceShaper<double> s = shaper(47.1, 55.4);
  for (double r : track_20()) EXPECT_EQ(s.next(r, kT), r);
}

TEST(ReferenceShaper, TrajectoryBeyondTheLimitsIsShaped) {
  // The same move with U below its 55.36 °/s² lags it: the pass-through test can fail.
  control::ReferenceShaper<double> s = shaper(47.1, 50.0);
  double worst = 0.0;
  for (double r : track_20()) worst = std::max(worst, std::fabs(s.next(r, kT) - r));
  EXPECT_GT(worst, 0.1);
}

TEST(ReferenceShaper, NonFiniteReferencePassesAndKeepsTheState) {
  control::ReferenceShaper<double> s = shaper(47.1, 55.4);
  EXPECT_EQ(s.next(0.0, kT), 0.0);
  const double a = s.next(10.0, kT);
  EXPECT_GT(a, 0.0);
  EXPECT_TRUE(std::isnan(s.next(std::numeric_limits<double>::quiet_NaN(), kT)));
  control::ReferenceShaper<double> t = shaper(47.1, 55.4);
  t.next(0.0, kT);
  t.next(10.0, kT);
  EXPECT_EQ(s.next(10.0, kT), t.next(10.0, kT));  // the NaN sample changed nothing
}

}  // namespace
