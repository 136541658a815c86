// Every tsk::Shape against the fl::Term whose formula it follows: random valid parameters and
// heights in (0, 1], random x around the term, and every exact breakpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "fl_terms.hpp"
#include "max_diff.hpp"
#include "random_terms.hpp"

namespace {

using flcheck::MaxDiff;
using flcheck::Term;

constexpr int kParameterSets = 10000;
constexpr int kRandomX = 25;
constexpr double kTolerance = 1e-9;

class Membership : public ::testing::TestWithParam<tsk::Shape> {};

TEST_P(Membership, MatchesFuzzylite) {
  const tsk::Shape shape = GetParam();
  flcheck::Rng rng(0x3E3B0000ULL + static_cast<unsigned long long>(shape));
  MaxDiff random_x, at_breakpoints;
  long skipped = 0;
  for (int k = 0; k < kParameterSets; ++k) {
    const double lo = flcheck::uniform(rng, -100, 50);
    const double hi = lo + flcheck::uniform(rng, 0.5, 200);
    const Term t = flcheck::random_term(shape, lo, hi, rng);
    ASSERT_EQ(tsk::validate_term(t), tsk::Status::Ok) << flcheck::describe(t);
    const auto theirs = flcheck::to_fl(t, "t");
    const auto check = [&](MaxDiff& m, double x) {
      m.add(tsk::membership(t, x), theirs->membership(x), [&](std::ostream& s) {
        s << "set " << k << ' ' << flcheck::describe(t) << " at x=" << x;
      });
    };
    const double margin = 0.25 * (hi - lo);
    for (int i = 0; i < kRandomX; ++i) {
      const double x = flcheck::uniform(rng, lo - margin, hi + margin);
      if (flcheck::in_tolerance_band(t, x)) {
        ++skipped;  // fuzzylite snaps to the breakpoint there, by design (fl_terms.hpp)
        continue;
      }
      check(random_x, x);
    }
    for (double p : flcheck::breakpoints(t)) check(at_breakpoints, p);
    if (std::isfinite(t.a)) check(at_breakpoints, t.a);  // also the smooth shapes' centre
  }
  EXPECT_LE(random_x.max(), kTolerance) << random_x.where();
  EXPECT_LE(at_breakpoints.max(), kTolerance) << at_breakpoints.where();
  std::cout << "[ fuzzylite ] " << tsk::to_string(shape) << ": " << random_x.count()
            << " random x (" << skipped << " in a tolerance band, skipped), max |diff| "
            << random_x.max() << "; " << at_breakpoints.count() << " breakpoints, max |diff| "
            << at_breakpoints.max() << '\n';
  RecordProperty("max_abs_diff", flcheck::str(std::fmax(random_x.max(), at_breakpoints.max())));
}

INSTANTIATE_TEST_SUITE_P(AllShapes, Membership, ::testing::ValuesIn(flcheck::kAllShapes),
                         [](const ::testing::TestParamInfo<tsk::Shape>& p) {
                           return std::string(tsk::to_string(p.param));
                         });

// fuzzylite's Op::isEq treats |x - p| < 1e-6 as x == p; tsk compares exactly. Both differences
// below are by design and kept out of the random checks (fl_terms.hpp, random_terms.hpp).
TEST(ToleranceBand, FuzzyliteSnapsWithinMachEps) {
  // x in the band of a breakpoint: fuzzylite takes the peak's branch.
  const Term tri = tsk::triangle(0.0, 1.0, 2.0);
  const double x = 1 + 5e-7;
  ASSERT_TRUE(flcheck::in_tolerance_band(tri, x));
  EXPECT_EQ(flcheck::to_fl(tri, "t")->membership(x), 1.0);
  EXPECT_NEAR(tsk::membership(tri, x), 1 - 5e-7, 1e-15);
  // Breakpoints closer than 1e-6: fuzzylite's Ramp is then empty, tsk's a steep ramp.
  const Term ramp = tsk::ramp(0.0, 5e-7);
  EXPECT_EQ(flcheck::to_fl(ramp, "t")->membership(1.0), 0.0);
  EXPECT_EQ(tsk::membership(ramp, 1.0), 1.0);
}

// Zero-width Gaussian and Bell: fuzzylite divides 0 by 0 at the centre and returns NaN; tsk
// returns the height there, by design (membership.hpp: "never NaN"). Away from the centre both
// give 0 for a positive slope.
TEST(DegenerateShapes, ZeroWidthIsASpikeWhereFuzzyliteGivesNan) {
  const double h = 0.75;
  for (const Term& t : {tsk::gaussian(2.0, 0.0, h), tsk::bell(2.0, 0.0, 1.5, h)}) {
    const auto theirs = flcheck::to_fl(t, "t");
    EXPECT_TRUE(std::isnan(theirs->membership(2.0))) << flcheck::describe(t);
    EXPECT_EQ(tsk::membership(t, 2.0), h) << flcheck::describe(t);
    for (const double x : {-1e3, 1.999, 2.001, 7.0}) {
      EXPECT_EQ(tsk::membership(t, x), theirs->membership(x))
          << flcheck::describe(t) << " at x=" << x;
    }
  }
}

// A zero-width Bell is the limit w -> 0: off the centre it follows fuzzylite's
// 1 / (1 + inf^(2s)), which is h for s < 0 and h / 2 for s = 0.
TEST(DegenerateShapes, ZeroWidthBellWithNonPositiveSlopeMatchesFuzzylite) {
  for (const double slope : {-1.0, 0.0}) {
    const Term t = tsk::bell(2.0, 0.0, slope, 0.75);
    const auto theirs = flcheck::to_fl(t, "t");
    for (const double x : {-1e3, 1.5, 2.5, 7.0}) {
      EXPECT_EQ(tsk::membership(t, x), theirs->membership(x))
          << flcheck::describe(t) << " at x=" << x;
    }
  }
}

}  // namespace
