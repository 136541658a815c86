// The grid fast path against the general engine it is compiled from: the same outputs and
// statuses bit for bit (random grids, both conjunctions, clamped and open inputs, exact peaks,
// out-of-range and non-finite inputs), and the rule bases it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "tsk.hpp"

namespace {

template <typename T>
using General = tsk::Engine<T, 3, 2, 12, 35>;
template <typename T>
using Grid = tsk::GridEngine<T, 3, 2, 7, 5>;

// Peaks of an ordered partition: shoulders at the ends, triangles between neighbours.
template <typename T>
tsk::Term<T> partition_term(const std::vector<T>& p, std::size_t i) {
  const std::size_t n = p.size();
  if (i == 0) return tsk::left_shoulder(p[0], p[1]);
  if (i + 1 == n) return tsk::right_shoulder(p[n - 2], p[n - 1]);
  return tsk::triangle(p[i - 1], p[i], p[i + 1]);
}

template <typename T>
std::vector<T> random_peaks(std::mt19937& rng, std::size_t n, T span) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<T> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(static_cast<T>(u(rng)) * span);
  std::sort(p.begin(), p.end());
  for (std::size_t i = 1; i < n; ++i) {
    if (!(p[i] > p[i - 1])) p[i] = p[i - 1] + span / T(100);
  }
  return p;
}

template <typename T>
struct Case {
  General<T> general;
  std::vector<T> peaks[2];
};

// A random grid of n0 × n1 rules in shuffled order, random weights and linear consequents.
template <typename T>
Case<T> random_case(std::mt19937& rng, tsk::Conjunction conjunction, bool clamp) {
  std::uniform_int_distribution<std::size_t> n0(2, 7), n1(2, 5);
  std::uniform_real_distribution<double> c(-5.0, 5.0), w(0.2, 1.0);
  Case<T> k;
  k.peaks[0] = random_peaks<T>(rng, n0(rng), T(20));
  k.peaks[1] = random_peaks<T>(rng, n1(rng), T(90));
  General<T>& g = k.general;
  g.set_conjunction(conjunction);
  g.add_input({T(-25), T(25), clamp});
  g.add_input({T(-100), T(100), clamp});
  g.add_input({});
  g.add_output({tsk::Defuzzifier::WeightedAverage, T(50), false, T(0), T(100)});
  g.add_output({tsk::Defuzzifier::WeightedSum, T(-1), false, T(0), T(0)});
  tsk::Index first[2] = {};
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t i = 0; i < k.peaks[a].size(); ++i) {
      const tsk::Index t = g.add_term(static_cast<tsk::Index>(a), partition_term(k.peaks[a], i));
      if (i == 0) first[a] = t;
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  for (std::size_t i = 0; i < k.peaks[0].size(); ++i)
    for (std::size_t j = 0; j < k.peaks[1].size(); ++j) cells.push_back({i, j});
  std::shuffle(cells.begin(), cells.end(), rng);
  for (const auto& [i, j] : cells) {
    const tsk::Index r = g.add_rule(static_cast<T>(w(rng)));
    // Conditions in either order: the product and the minimum do not depend on it.
    if (((i + j) & 1u) == 0) {
      g.add_condition(r, static_cast<tsk::Index>(first[0] + i));
      g.add_condition(r, static_cast<tsk::Index>(first[1] + j));
    } else {
      g.add_condition(r, static_cast<tsk::Index>(first[1] + j));
      g.add_condition(r, static_cast<tsk::Index>(first[0] + i));
    }
    for (tsk::Index o = 0; o < 2; ++o) {
      g.set_linear(r, o, {static_cast<T>(c(rng)), static_cast<T>(c(rng)), static_cast<T>(c(rng))},
                   static_cast<T>(10.0 * c(rng)));
    }
  }
  EXPECT_EQ(g.validate(), tsk::Status::Ok);
  return k;
}

template <typename T>
void expect_identical(const General<T>& g, const Grid<T>& fast, const T (&in)[3]) {
  T a[2] = {T(7), T(7)}, b[2] = {T(8), T(8)};
  const tsk::Status sa = g.evaluate(in, a);
  const tsk::Status sb = fast.evaluate(in, b);
  ASSERT_EQ(sa, sb) << in[0] << ", " << in[1];
  for (int o = 0; o < 2; ++o) {
    // Bit for bit (NaN never comes out; both give fallbacks instead).
    ASSERT_EQ(a[o], b[o]) << "output " << o << " at " << in[0] << ", " << in[1];
  }
}

template <typename T>
void identical_on_random_grids(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x0(-30.0, 30.0), x1(-120.0, 120.0), x2(-20.0, 20.0);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const tsk::Conjunction conj =
        trial % 2 == 0 ? tsk::Conjunction::Product : tsk::Conjunction::Minimum;
    Case<T> k = random_case<T>(rng, conj, trial % 3 != 0);
    Grid<T> fast;
    ASSERT_EQ(fast.compile(k.general), tsk::Status::Ok);
    for (int s = 0; s < 400; ++s) {
      const T in[3] = {static_cast<T>(x0(rng)), static_cast<T>(x1(rng)), static_cast<T>(x2(rng))};
      expect_identical(k.general, fast, in);
      ++compared;
    }
    for (T p0 : k.peaks[0]) {  // exactly on the peaks, where neighbours' degrees are 0
      for (T p1 : k.peaks[1]) {
        const T in[3] = {p0, p1, T(1)};
        expect_identical(k.general, fast, in);
      }
    }
    const T inf = std::numeric_limits<T>::infinity();
    const T odd[][3] = {{T(1e30), T(-1e30), T(0)},
                        {std::numeric_limits<T>::quiet_NaN(), T(0), T(0)},
                        {T(0), inf, T(0)},
                        {T(0), T(0), -inf},
                        {T(1e30), T(0), T(1e30)}};  // huge consequents
    for (const auto& in : odd) expect_identical(k.general, fast, in);
  }
  EXPECT_GT(compared, 20000);
}

TEST(GridEngine, IdenticalToTheGeneralEngineInDouble) { identical_on_random_grids<double>(11); }
TEST(GridEngine, IdenticalToTheGeneralEngineInFloat) { identical_on_random_grids<float>(12); }

TEST(GridEngine, NotValidatedUntilCompiled) {
  Grid<double> fast;
  const double in[3] = {0.0, 0.0, 0.0};
  double out[2];
  EXPECT_EQ(fast.evaluate(in, out), tsk::Status::NotValidated);
  General<double> unvalidated;
  EXPECT_EQ(fast.compile(unvalidated), tsk::Status::NotValidated);
  EXPECT_FALSE(fast.valid());
}

// A valid 3 × 2 general engine, changed by `spoil` before it is validated and compiled.
struct Refusal {
  const char* what;
  void (*spoil)(General<double>& g);
  tsk::Status expected;
};

General<double> grid_with(void (*spoil)(General<double>&)) {
  General<double> g;
  g.set_conjunction(tsk::Conjunction::Product);
  g.add_input({});
  g.add_input({});
  g.add_output({});
  const std::vector<double> p0 = {-1.0, 0.0, 1.0}, p1 = {-5.0, 5.0};
  for (std::size_t i = 0; i < 3; ++i) g.add_term(0, partition_term(p0, i));
  for (std::size_t i = 0; i < 2; ++i) g.add_term(1, partition_term(p1, i));
  for (tsk::Index i = 0; i < 3; ++i) {
    for (tsk::Index j = 0; j < 2; ++j) {
      const tsk::Index r = g.add_rule();
      g.add_condition(r, i);
      g.add_condition(r, static_cast<tsk::Index>(3 + j));
      g.set_constant(r, 0, static_cast<double>(i + j));
    }
  }
  if (spoil != nullptr) spoil(g);
  EXPECT_EQ(g.validate(), tsk::Status::Ok);
  return g;
}

class GridRefusals : public ::testing::TestWithParam<Refusal> {};

TEST_P(GridRefusals, LeaveTheGridInvalid) {
  Grid<double> fast;
  EXPECT_EQ(fast.compile(grid_with(GetParam().spoil)), GetParam().expected);
  EXPECT_FALSE(fast.valid());
}

INSTANTIATE_TEST_SUITE_P(
    Table, GridRefusals,
    ::testing::Values(
        Refusal{"a_rule_on_one_input",
                [](General<double>& g) {
                  const tsk::Index r = g.add_rule();
                  g.add_condition(r, 0);
                  g.set_constant(r, 0, 1.0);
                },
                tsk::Status::InvalidParameter},
        Refusal{"a_negated_condition",
                [](General<double>& g) {
                  const tsk::Index r = g.add_rule();
                  g.add_condition(r, 0, true);
                  g.add_condition(r, 3);
                  g.set_constant(r, 0, 1.0);
                },
                tsk::Status::InvalidParameter},
        Refusal{"two_rules_on_one_pair",
                [](General<double>& g) {
                  const tsk::Index r = g.add_rule();
                  g.add_condition(r, 1);
                  g.add_condition(r, 4);
                  g.set_constant(r, 0, 1.0);
                },
                tsk::Status::InvalidParameter},
        Refusal{"overlapping_beyond_the_neighbours",
                [](General<double>& g) { g.add_term(0, tsk::triangle(-3.0, 2.0, 3.0)); },
                tsk::Status::InvalidParameter},
        Refusal{"a_curved_term", [](General<double>& g) { g.add_term(1, tsk::gaussian(9.0, 1.0)); },
                tsk::Status::InvalidParameter},
        Refusal{"a_third_premise_input",
                [](General<double>& g) {
                  g.add_input({});
                  const tsk::Index term = g.add_term(2, tsk::triangle(0.0, 1.0, 2.0));
                  const tsk::Index r = g.add_rule();
                  g.add_condition(r, term);
                  g.add_condition(r, 0);
                  g.set_constant(r, 0, 1.0);
                },
                tsk::Status::InvalidParameter}),
    [](const ::testing::TestParamInfo<Refusal>& i) { return std::string(i.param.what); });

}  // namespace
