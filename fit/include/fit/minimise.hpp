// fit/minimise.hpp — minimises a scalar objective over parameters with NLopt.
//
// Each parameter is searched on [0, 1] (fit/parameter.hpp). Stages: the start point is evaluated
// first, at the parameters' exact start values (its cost is the stated starting cost), then the
// optional global stage (GN_*, from the start), then the local stage (LN_*, from the best point
// so far, with the initial step and tolerance in units of each range), optionally preceded by a
// scan of the parameters that have a resolution over their grid and a multi-start from the
// scan's best basins. The best point is tracked
// here, not taken from NLopt, so an early stop (roundoff, forced stop) still returns the best
// cost seen. nlopt::srand(seed) makes the stochastic algorithms repeatable: with a
// deterministic objective, the whole run is.
#ifndef FIT_MINIMISE_HPP
#define FIT_MINIMISE_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fit/parameter.hpp"

namespace fit {

struct Stages {
  std::string algorithm = "LN_BOBYQA";
  std::string global_algorithm;  ///< "" = no global stage
  int max_evals = 200;           ///< local stage (0: none)
  int global_evals = 0;          ///< global stage (when global_algorithm is set)
  bool scan_resolved = false;    ///< before the local stage: every parameter with a resolution
                                 ///< scanned over its grid, in turn, from the best point so far
  /// The scan over the product of the resolved parameters' grids from the best point so far,
  /// instead of one at a time: for resolved parameters that trade against each other, where
  /// moving one alone only raises the cost.
  bool scan_jointly = false;
  /// A multi-start after the joint scan: a short local stage (`start_evals` evaluations) from
  /// each of the `scan_starts` best basins of the scan (grid points no worse than any point one
  /// step away), then the local stage from the best point found. For a cost that is multimodal
  /// in the resolved parameters: each basin has its own optimum of the continuous ones, and a
  /// scan taken at one basin's optimum ranks the others too high. 1: the scan's best only.
  int scan_starts = 1;
  int start_evals = 300;
  /// The local stages (the multi-start's too) keep the resolved parameters at their grid point
  /// and move the continuous ones only: the cost is flat between grid steps, so a local stage
  /// that moves them jumps between basins blindly; the scan is what moves them.
  bool hold_resolved = false;
  double initial_step = 0.1;  ///< local stage's first step, in units of each range
  double xtol_rel = 1e-4;     ///< stop when a step changes the normalised point less than this
  std::uint64_t seed = 1;     ///< nlopt::srand (stochastic algorithms)
};

/// One evaluation, as the observer sees it.
struct Step {
  int eval = 0;       ///< 0: the start point
  std::string stage;  ///< "start", "global", "scan", "multistart" or "local"
  const std::vector<double>* x = nullptr;
  double cost = 0.0;
  double best = 0.0;  ///< best cost so far, this one included
  bool improved = false;
};

/// The cost of a parameter vector (one value per parameter, in their order).
using Objective = std::function<double(const std::vector<double>& x)>;
using Observer = std::function<void(const Step& step)>;

struct Minimum {
  std::vector<double> start, best;
  double start_cost = 0.0, best_cost = 0.0;
  int evals = 0;                          ///< evaluations after the start point
  std::vector<std::string> stop_reasons;  ///< one per stage, e.g. "local LN_BOBYQA: XTOL_REACHED"
};

/// Throws FitError for bad parameters (check()) or an unknown algorithm name.
Minimum minimise(const std::vector<Parameter>& parameters, const Stages& stages,
                 const Objective& objective, const Observer& observer = {});

}  // namespace fit

#endif  // FIT_MINIMISE_HPP
