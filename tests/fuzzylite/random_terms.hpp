// Random terms that pass tsk::validate_term, for the cross-checks against fuzzylite.
//
// Breakpoints are either equal (degenerate shapes: spikes, steps, crisp edges) or at least
// 1e-3 of the span apart, far more than fuzzylite's 1e-6 tolerance, so that evaluating exactly
// at one breakpoint never falls in the tolerance band of another (see fl_terms.hpp). Widths of
// Gaussian and Bell are never 0: there fuzzylite computes 0/0 (DegenerateShapes documents it).
#ifndef TSK_TESTS_FUZZYLITE_RANDOM_TERMS_HPP
#define TSK_TESTS_FUZZYLITE_RANDOM_TERMS_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

#include "tsk.hpp"

namespace flcheck {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }

/// Heights in (0, 1], often exactly 1.
inline double random_height(Rng& rng) { return chance(rng, 0.3) ? 1.0 : 1.0 - uniform(rng, 0, 1); }

/// N sorted points in [lo, hi]; each equals its predecessor with probability 0.1.
template <std::size_t N>
std::array<double, N> sorted_points(Rng& rng, double lo, double hi) {
  const double min_gap = 1e-3 * (hi - lo);
  for (;;) {
    std::array<double, N> p{};
    for (double& v : p) v = uniform(rng, lo, hi);
    std::sort(p.begin(), p.end());
    for (std::size_t i = 1; i < N; ++i) {
      if (chance(rng, 0.1)) p[i] = p[i - 1];
    }
    bool spread = true;
    for (std::size_t i = 1; i < N; ++i) {
      if (p[i] != p[i - 1] && p[i] - p[i - 1] < min_gap) spread = false;
    }
    if (spread) return p;
  }
}

/// A random valid term of shape s whose interesting part lies in [lo, hi].
inline tsk::Term<double> random_term(tsk::Shape s, double lo, double hi, Rng& rng) {
  const double inf = std::numeric_limits<double>::infinity();
  const double span = hi - lo;
  const double h = random_height(rng);
  switch (s) {
    case tsk::Shape::Triangle: {
      const auto p = sorted_points<3>(rng, lo, hi);
      return tsk::triangle(chance(rng, 0.1) ? -inf : p[0], p[1], chance(rng, 0.1) ? inf : p[2], h);
    }
    case tsk::Shape::Trapezoid: {
      auto p = sorted_points<4>(rng, lo, hi);
      if (chance(rng, 0.2)) p[0] = p[1] = -inf;  // left shoulder
      if (chance(rng, 0.2)) p[2] = p[3] = inf;   // right shoulder
      return tsk::trapezoid(p[0], p[1], p[2], p[3], h);
    }
    case tsk::Shape::Rectangle: {
      const auto p = sorted_points<2>(rng, lo, hi);
      return tsk::rectangle(p[0], p[1], h);
    }
    case tsk::Shape::Gaussian:
      return tsk::gaussian(uniform(rng, lo, hi), span * uniform(rng, 0.02, 0.5), h);
    case tsk::Shape::Bell: {
      // fuzzylite allows any slope; a negative one turns the bell upside down.
      const double slope = chance(rng, 0.1) ? uniform(rng, -3, -0.2) : uniform(rng, 0.2, 5);
      return tsk::bell(uniform(rng, lo, hi), span * uniform(rng, 0.02, 0.5), slope, h);
    }
    case tsk::Shape::Sigmoid: {
      const double slope = chance(rng, 0.05) ? 0.0 : uniform(rng, -40, 40) / span;
      return tsk::sigmoid(uniform(rng, lo, hi), slope, h);
    }
    case tsk::Shape::SShape:
    case tsk::Shape::ZShape: {
      const auto p = sorted_points<2>(rng, lo, hi);
      return s == tsk::Shape::SShape ? tsk::s_shape(p[0], p[1], h) : tsk::z_shape(p[0], p[1], h);
    }
    case tsk::Shape::PiShape: {
      const auto p = sorted_points<4>(rng, lo, hi);
      // Sometimes the falling edge starts before the rising one ends (c < b), also valid.
      if (chance(rng, 0.2)) return tsk::pi_shape(p[0], p[2], p[1], p[3], h);
      return tsk::pi_shape(p[0], p[1], p[2], p[3], h);
    }
    case tsk::Shape::Ramp: {
      const auto p = sorted_points<2>(rng, lo, hi);
      return chance(rng, 0.5) ? tsk::ramp(p[0], p[1], h) : tsk::ramp(p[1], p[0], h);
    }
  }
  return {};
}

constexpr tsk::Shape kAllShapes[] = {
    tsk::Shape::Triangle, tsk::Shape::Trapezoid, tsk::Shape::Rectangle, tsk::Shape::Gaussian,
    tsk::Shape::Bell,     tsk::Shape::Sigmoid,   tsk::Shape::SShape,    tsk::Shape::ZShape,
    tsk::Shape::PiShape,  tsk::Shape::Ramp};

}  // namespace flcheck

#endif  // TSK_TESTS_FUZZYLITE_RANDOM_TERMS_HPP
