// learn/hybrid.hpp — ANFIS's hybrid learning of a TSK from (input, command) samples.
//
// The model: the grid partition of learn/partition.hpp, product conjunction, weighted average,
// one first-order consequent per rule and output, y_o = Σ_r w̄_r(x)·(Σ_i c_{o,r,i}·x_i + k_{o,r}),
// w̄ the normalised rule degrees. For fixed premises the commands are linear in the consequents:
// they come from one linear least-squares solve (fit/linear_least_squares.hpp), exact on data
// the model can represent. The premises are then fitted by Levenberg–Marquardt
// (fit/levenberg_marquardt.hpp) on the training residuals with the consequents re-solved at
// every point (variable projection: each residual evaluation is a least-squares pass), so one
// iteration is one epoch of the hybrid rule. After every epoch the validation RMSE is measured;
// learning stops when it has not improved for `patience` epochs, and the premises of the best
// validation epoch are kept (early stopping).
//
// Not every consequent is determined by the data: a rule the data never fire, and, with the
// triangle partition, one direction per input inside the outer peaks (there the degrees
// interpolate the peaks linearly, Σ w̄_r·p_r,i = x_i, so adding δ to every rule's coefficient of
// x_i and −δ·p_r,i to its constant changes no output; only samples beyond an outer peak pin it).
// The solve keeps what the data determine and takes the rest from one affine law fitted to all
// the data (fit/linear_least_squares.hpp's prior), so an unfired rule flies the global law.
#ifndef LEARN_HYBRID_HPP
#define LEARN_HYBRID_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "learn/partition.hpp"

namespace learn {

/// Samples: x row-major (size() × inputs, the premise inputs first), one target vector per output.
struct Data {
  std::size_t inputs = 0;
  std::vector<double> x;
  std::vector<std::vector<double>> y;
  std::size_t size() const noexcept { return inputs == 0 ? 0 : x.size() / inputs; }
};

/// Consequents per output: rule r's coefficients at [r·(n+1) + i] for input i, its constant at
/// [r·(n+1) + n] (the order of a Linear term's parameters).
using Consequents = std::vector<std::vector<double>>;

struct Options {
  bool learn_premises = true;
  int max_epochs = 50;
  int patience = 5;               ///< epochs without a better validation RMSE before stopping
  double rank_tolerance = 1e-10;  ///< directions weaker than this are taken from the prior
};

struct Epoch {
  int epoch = 0;  ///< 0: the initial premises
  double train_rmse = 0.0, validation_rmse = 0.0;
};

struct Learned {
  Partition partition;
  std::size_t inputs = 0;  ///< consequent inputs (the data's columns)
  std::vector<double> premises;
  Consequents consequents;
  std::vector<Epoch> history;
  int best_epoch = 0;
  std::string stop_reason;  ///< "premises fixed", "early stopping", or the optimiser's reason
  double train_rmse = 0.0, validation_rmse = 0.0;  ///< at the kept epoch (NaN: no validation)
};

/// Normalised rule degrees (size() × rules, row-major) of every sample.
std::vector<double> rule_weights(const Partition& p, const std::vector<double>& premises,
                                 const Data& d);

/// The least-squares consequents for fixed premises. Throws fit::FitError for a sample no rule
/// fires or data that cannot pose the problem.
Consequents fit_consequents(const Partition& p, const std::vector<double>& premises, const Data& d,
                            double rank_tolerance = Options{}.rank_tolerance);

/// The model's outputs for every sample: one vector per output.
std::vector<std::vector<double>> predict(const Partition& p, const std::vector<double>& premises,
                                         const Consequents& c, const Data& d);

/// √(mean squared error) over every sample and output; NaN for no samples.
double rmse(const std::vector<std::vector<double>>& predicted, const Data& d);

/// Hybrid learning from `start` premises (uniform_premises() for a fresh start). `validation`
/// may be empty: then no early stopping, and validation_rmse is NaN.
Learned learn(const Partition& p, const std::vector<double>& start, const Data& train,
              const Data& validation, const Options& options = {});

}  // namespace learn

#endif  // LEARN_HYBRID_HPP
