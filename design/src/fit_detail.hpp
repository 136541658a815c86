// design/src/fit_detail.hpp — what the one- and two-input consequent fits share.
#ifndef DESIGN_SRC_FIT_DETAIL_HPP
#define DESIGN_SRC_FIT_DETAIL_HPP

#include <Eigen/Dense>

#include "tsk.hpp"

namespace design::detail {

/// The stretch of a curve a rule stands for, in the local rule: a triangle's line passes
/// through the curve at its peak with the curve's mean slope over its support; a trapezoid's or
/// shoulder's line joins the curve's values at the two ends of its plateau (inside the range).
struct TermSpan {
  double core = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};
TermSpan span_of(const tsk::Term<double>& t, double min, double max);

/// X minimising ‖A·X − B‖² + λ‖X − P‖² column by column, λ = 1e-10·‖A‖²/cols: the fitting
/// layer's linear least squares with its ridge (fit/linear_least_squares.hpp). The prior P (the
/// local rule's consequents) keeps the problem from ever being singular and costs nothing
/// measurable on the gap.
Eigen::MatrixXd regularised_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                  const Eigen::MatrixXd& prior);

}  // namespace design::detail

#endif  // DESIGN_SRC_FIT_DETAIL_HPP
