// The error bound of a Q(F) PartitionEngine against the same model in double, at one input
// (docs/tsk.md, "Fixed point", derives it). The input x is the one both engines see (a Q(F)
// number); `exact` is the model in double, whose constants the fixed engine holds rounded.
//
// With LSB = 2^-F, for every term i whose support holds x, on an edge of width w_i:
//   ε_μ,i = LSB (1/2 + w_i/2 + 1/w_i)   degree: product rounding, the rounded slope 1/w_i
//                                        over at most w_i, the rounded breakpoints
//   ε_z,i = LSB (1 + |x|/2)             consequent: rounded slope over |x|, rounded offset,
//                                        product rounding
//   |Δy| <= [Σ ε_μ,i |z_i − y| + Σ μ_i ε_z,i + Σ (ε_μ,i ε_z,i + LSB/2)] / (S − Σ ε_μ,i) + LSB/2
// where S = Σ μ_i and y are the exact firing total and output (weighted average). A weighted
// sum drops the division: |Δy| <= Σ (ε_μ,i |z_i| + μ_i ε_z,i + ε_μ,i ε_z,i + LSB/2).
#ifndef TSK_TESTS_FIXED_ERROR_BOUND_HPP
#define TSK_TESTS_FIXED_ERROR_BOUND_HPP

#include <cmath>
#include <cstddef>
#include <limits>

#include "tsk.hpp"

namespace fixed_error_bound {

// Width of the edge of `t` that x lies on (0 on a plateau or an open side).
inline double edge_width(const tsk::Term<double>& t, double x) {
  double a = t.a, b = t.b, c = t.c, d = t.d;
  if (t.shape == tsk::Shape::Triangle) {
    d = t.c;
    c = t.b;
  } else if (t.shape == tsk::Shape::Rectangle) {
    return 0.0;
  }
  if (x < b && std::isfinite(a)) return b - a;
  if (x > c && std::isfinite(d)) return d - c;
  return 0.0;
}

template <std::size_t N, std::size_t M>
double partition(const tsk::PartitionEngine<double, N, M>& exact, double x, tsk::Index output,
                 int frac_bits = 16) {
  const double lsb = std::ldexp(1.0, -frac_bits);
  double y[M] = {};
  (void)exact.evaluate(x, y);
  double total = 0.0, spread = 0.0, consequent = 0.0, cross = 0.0, eps_total = 0.0;
  for (tsk::Index i = 0; i < exact.num_terms(); ++i) {
    const tsk::Term<double>& t = exact.term(i);
    const tsk::Support<double> s = tsk::support(t);
    if (x < s.lo || x > s.hi) continue;
    const double mu = exact.weight(i) * tsk::membership(t, x);
    const double w = edge_width(t, x);
    const double eps_mu = lsb * (0.5 + (w > 0.0 ? 0.5 * w + 1.0 / w : 0.0));
    const double eps_z = lsb * (1.0 + 0.5 * std::fabs(x));
    const double z = exact.slope(i, output) * x + exact.offset(i, output);
    const bool average = exact.output(output).defuzzifier == tsk::Defuzzifier::WeightedAverage;
    total += mu;
    eps_total += eps_mu;
    spread += eps_mu * std::fabs(average ? z - y[output] : z);
    consequent += mu * eps_z;
    cross += eps_mu * eps_z + 0.5 * lsb;
  }
  const bool average = exact.output(output).defuzzifier == tsk::Defuzzifier::WeightedAverage;
  if (!average) return spread + consequent + cross;
  if (total - eps_total <= 0.0)
    return std::numeric_limits<double>::infinity();  // too weakly fired to bound
  return (spread + consequent + cross) / (total - eps_total) + 0.5 * lsb;
}

}  // namespace fixed_error_bound

#endif  // TSK_TESTS_FIXED_ERROR_BOUND_HPP
