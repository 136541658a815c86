// fit/levenberg_marquardt.hpp — minimises Σ r(x)² by Levenberg–Marquardt, within the priors.
//
// The derivative-based counterpart of fit::least_squares (whose NLopt stages need no Jacobian):
// for residuals that are smooth in the parameters it converges in a few iterations, to the
// data's precision. Like every fit here it works on u ∈ [0, 1] per parameter
// (fit/parameter.hpp), so the damping and the steps compare parameters of any unit. Each
// iteration: J = ∂r/∂u by central differences (one-sided at a bound), the step solves
// (JᵀJ + λ·diag(JᵀJ)) δ = −Jᵀr, the trial point is u + δ clamped into the box; an accepted step
// (lower cost) divides λ by 3, a rejected one multiplies it by 4. It stops when a step lowers the
// cost by less than `cost_tolerance` relative to it, when the step is shorter than
// `step_tolerance`, after `max_iterations`, when λ exceeds 1e12, or when the observer asks.
#ifndef FIT_LEVENBERG_MARQUARDT_HPP
#define FIT_LEVENBERG_MARQUARDT_HPP

#include <functional>
#include <string>
#include <vector>

#include "fit/parameter.hpp"
#include "fit/uncertainty.hpp"

namespace fit {

struct MarquardtOptions {
  int max_iterations = 100;
  double initial_damping = 1e-3;  ///< λ at the start
  double difference_step = 1e-6;  ///< finite-difference step in u (fraction of each range)
  double cost_tolerance = 1e-14;  ///< relative decrease of Σ r² below which it has converged
  double step_tolerance = 1e-12;  ///< |δ| in u below which it has converged
};

/// After each accepted step: its number (1, 2, ...), the point (parameter values) and Σ r².
struct MarquardtStep {
  int iteration = 0;
  const std::vector<double>* x = nullptr;
  double cost = 0.0;
  double damping = 0.0;
};
/// Returns false to stop (early stopping on validation data, a budget of time).
using MarquardtObserver = std::function<bool(const MarquardtStep& step)>;

struct MarquardtResult {
  std::vector<double> start, best;
  double start_cost = 0.0, best_cost = 0.0;
  int iterations = 0;   ///< accepted steps
  int evaluations = 0;  ///< of the residual function, differences included
  std::string stop_reason;
};

/// Throws FitError for bad parameters (check()), a residual vector that changes length or holds
/// a non-finite value, or fewer residuals than parameters.
MarquardtResult levenberg_marquardt(const std::vector<Parameter>& parameters,
                                    const ResidualFunction& residuals,
                                    const MarquardtOptions& options = {},
                                    const MarquardtObserver& observer = {});

}  // namespace fit

#endif  // FIT_LEVENBERG_MARQUARDT_HPP
