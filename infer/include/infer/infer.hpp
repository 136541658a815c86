// infer/infer.hpp — the bench inference: the unknowns (infer/unknowns.hpp) fitted so that the
// paper's e-only controller, designed for each candidate (infer/paper_controller.hpp), gives the
// paper's calibration figures on the estimate (infer/figures.hpp); then every figure, the
// validation ones included, on the inferred bench.
//
// The fit is fit::least_squares over the calibration figures' relative residuals (each figure
// weighs alike), with the project's NLopt stages: the start bench, a global stage (GN_CRS2_LM,
// two thirds of the budget) and a local one (LN_BOBYQA, the rest). Each parameter's Jacobian
// step is 1 % of its prior range (fit::Parameter::resolution): a trial's figures move in small
// jumps as the pulse quantum and the ESC frames shift, so a finer difference measures those
// jumps rather than the slope. At the optimum, the Jacobian gives the uncertainties and the
// directions the figures leave free; a one-at-a-time profile moves each parameter by ±10 % of
// its range and reports the change of the calibration cost.
#ifndef INFER_INFER_HPP
#define INFER_INFER_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "bicopter/report/paper_results.hpp"
#include "design/design.hpp"
#include "fit/least_squares.hpp"
#include "infer/figures.hpp"
#include "infer/unknowns.hpp"
#include "sim/scenario.hpp"

namespace infer {

struct Options {
  std::string start_bench;  ///< "" = the reference bench (the built-in defaults)
  std::string targets = "data/paper_results.toml";
  std::string design = "models/paper_e_only.design.toml";
  std::string scenarios = "scenarios";  ///< the directory of the experiments' scenario files
  ForcedReading reading = ForcedReading::Additive;
  int budget = 3000;  ///< calibration-cost evaluations after the start point
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = all cores
};

/// Everything the inference reads, checked before anything runs.
struct Problem {
  sim::SimConfig start;  ///< the start bench (bench keys; the rest default)
  bicopter::PaperResults paper;
  design::Design design;  ///< in the paper's form (paper_form)
  std::vector<Figure> figures;
  std::vector<sim::Scenario> scenarios;  ///< one per experiments_of(figures), on the start bench
  std::vector<Unknown> unknowns;
};

/// Throws bicopter::InputError (file:line:col) for a bad bench, targets, design or scenario.
Problem load_problem(const Options& options);

/// The bench of the unknowns at `x`: the start bench with them set.
sim::SimConfig bench_at(const Problem& p, const std::vector<double>& x);

/// The figures of `roles` simulated at `x` (the others keep got = 0).
std::vector<Figure> simulate(const Problem& p, const std::vector<double>& x,
                             const std::vector<Role>& roles, int threads);

/// The calibration figures' residuals at `x`.
std::vector<double> calibration_residuals(const Problem& p, const std::vector<double>& x,
                                          int threads);

struct ProfilePoint {
  std::string name;
  double lower_value = 0.0, upper_value = 0.0;  ///< the parameter at −10 % and +10 % of its range
  double lower_cost = 0.0, upper_cost = 0.0;    ///< the calibration cost there
};

struct Inference {
  fit::LeastSquares fit;
  sim::SimConfig bench;  ///< the inferred bench
  std::vector<Figure> start_figures, figures;
  std::vector<ProfilePoint> profile;
  double best_cost = 0.0;
  double seconds = 0.0;  ///< wall time of the whole inference
};

Inference infer(const Problem& p, const Options& options, const fit::Observer& observer = {});

}  // namespace infer

#endif  // INFER_INFER_HPP
