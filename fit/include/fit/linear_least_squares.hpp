// fit/linear_least_squares.hpp — the linear least-squares solve min ‖A·x − b‖², closest to a prior.
//
// One matrix A (m × n, rows are observations), any number of right-hand sides b with their own
// priors x₀. Among the minimisers, the one closest to x₀ is returned: a direction of x the data
// do not determine keeps the prior's value, every other is the data's alone (no ridge bias).
// Which directions the data determine is decided on A with unit-norm columns (so units do not
// matter): a complete orthogonal decomposition (Eigen, column-pivoted QR then the minimum-norm
// solve) treats a direction whose strength is below `rank_tolerance` of the strongest as
// undetermined. Never the normal equations, so a well-posed problem keeps its data's accuracy.
//
// With a `ridge` ρ > 0 it minimises ‖A·x − b‖² + λ‖x − x₀‖² instead, λ = ρ·‖A‖²/n (‖A‖ the
// Frobenius norm, so λ is ρ times the columns' mean square): every direction is then determined,
// and a weak one is pulled towards the prior by λ. The same decomposition solves the stacked
// system [A; √λ·I]·x = [b; √λ·x₀] in A's own units, a well-posed problem however singular A is.
#ifndef FIT_LINEAR_LEAST_SQUARES_HPP
#define FIT_LINEAR_LEAST_SQUARES_HPP

#include <cstddef>
#include <vector>

namespace fit {

/// A dense matrix in row-major order.
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> values;
  Matrix() = default;
  Matrix(std::size_t r, std::size_t c) : rows(r), cols(c), values(r * c, 0.0) {}
  double& operator()(std::size_t r, std::size_t c) { return values[r * cols + c]; }
  double operator()(std::size_t r, std::size_t c) const { return values[r * cols + c]; }
};

struct LinearOptions {
  double rank_tolerance = 1e-10;  ///< relative strength below which a direction is undetermined
  double ridge = 0.0;  ///< ρ ≥ 0: 0 is the plain solve, > 0 the ridge towards the prior
};

struct LinearSolution {
  std::vector<std::vector<double>> x;  ///< one per right-hand side
  std::size_t rank = 0;                ///< directions the data determine (≤ cols)
};

/// `prior` is empty (zeros) or one vector of a.cols values per right-hand side. Throws FitError
/// for mismatched sizes, non-finite entries or a negative or non-finite ridge.
LinearSolution linear_least_squares(const Matrix& a, const std::vector<std::vector<double>>& b,
                                    const std::vector<std::vector<double>>& prior = {},
                                    const LinearOptions& options = {});

}  // namespace fit

#endif  // FIT_LINEAR_LEAST_SQUARES_HPP
