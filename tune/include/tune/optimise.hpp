// tune/optimise.hpp — minimises a spec's cost with NLopt, from the start profile's values.
//
// Each parameter is searched on [0, 1] (linearly or logarithmically mapped onto its bounds), so
// one initial step and one tolerance suit all of them. Stages: the start point is evaluated
// first (its cost is the stated starting cost), then the optional global stage (GN_*, from the
// start), then the local stage (LN_*, from the best point so far). The best point is tracked
// here, not taken from NLopt, so an early stop (roundoff, forced stop) still returns the best
// cost seen. nlopt::srand(seed) makes the stochastic algorithms repeatable; with the
// scenarios' own seeds fixed, the whole run is deterministic.
#ifndef TUNE_OPTIMISE_HPP
#define TUNE_OPTIMISE_HPP

#include <functional>
#include <string>
#include <vector>

#include "fit/minimise.hpp"
#include "tune/evaluate.hpp"
#include "tune/spec.hpp"

namespace tune {

struct LogRow {
  int eval = 0;       ///< 0: the start point
  std::string stage;  ///< "start", "global" or "local"
  double cost = 0.0, objective = 0.0, penalty = 0.0;
  double best = 0.0;  ///< best cost so far, this row included
  bool feasible = true;
  std::vector<double> x;
};

struct TuneResult {
  std::vector<double> start, best;        ///< parameter values (spec order)
  Evaluation initial, final;              ///< at start and at best
  int evals = 0;                          ///< evaluations after the start point
  std::vector<std::string> stop_reasons;  ///< one per stage, e.g. "local: XTOL_REACHED"
  std::vector<LogRow> log;
};

/// Called after every evaluation; `improved` when it lowered the best cost.
using Progress = std::function<void(const LogRow& row, bool improved)>;

/// The spec's NLopt stages (algorithms, budgets, step, tolerance, seed) for fit::minimise.
fit::Stages stages_of(const Spec& spec);

TuneResult optimise(const Spec& spec, const Evaluator& evaluator, const Progress& progress = {});

/// tune_log.csv: eval, stage, cost, objective, penalty, best, feasible, one column per parameter.
std::string log_csv(const Spec& spec, const TuneResult& r);

}  // namespace tune

#endif  // TUNE_OPTIMISE_HPP
