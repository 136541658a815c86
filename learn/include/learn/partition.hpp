// learn/partition.hpp — the premises a learned TSK has: a grid partition of its inputs.
//
// Each premise input is covered by `terms` membership functions of one shape; the rules are
// every combination of one term per input (the grid), joined by the product. The premise
// inputs are the first of the model's inputs; the consequents may use more (e, ė premises and
// e, ė, ∫e in the consequents, as the paper's rules with the project's rate and integral terms).
// The premise parameters are the numbers that place the terms, in input order:
//   triangle  the peaks c_0 < … < c_{k−1}: term t is the triangle (c_{t−1}, c_t, c_{t+1}), the
//             outer terms open shoulders (1 beyond c_0 and c_{k−1}); neighbours cross at ½, so
//             the degrees of every input sum to 1 (a Ruspini partition, the paper's layout);
//   gaussian  the means c_0 < … < c_{k−1}, then the standard deviations σ_0 … σ_{k−1}.
// Every parameter moves within its prior box: a peak or mean at most 0.45 of the initial
// spacing from where it starts (so the order of the terms never changes), a σ between 0.1
// and 2 spacings.
#ifndef LEARN_PARTITION_HPP
#define LEARN_PARTITION_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "fit/parameter.hpp"
#include "tsk/membership.hpp"

namespace learn {

enum class Shape { Triangle, Gaussian };

struct InputPartition {
  std::string name;  ///< as the model names the input (e, de)
  double min = -1.0, max = 1.0;
  int terms = 3;  ///< at least 2
};

const char* to_string(Shape s) noexcept;

struct Partition {
  Shape shape = Shape::Triangle;
  std::vector<InputPartition> inputs;

  std::size_t rules() const;          ///< Π terms
  std::size_t premise_count() const;  ///< premise parameters
  /// Consequent unknowns per output: rules × (consequent inputs + 1).
  std::size_t regressors(std::size_t consequent_inputs) const;
};

/// Evenly spaced terms over each input's [min, max] (peaks or means at the ends and between).
std::vector<double> uniform_premises(const Partition& p);

/// The premise parameters with their prior boxes around `start` (see above).
std::vector<fit::Parameter> premise_parameters(const Partition& p,
                                               const std::vector<double>& start);

/// The terms of input `i` placed by `premises`, as the engine evaluates them.
std::vector<tsk::Term<double>> terms_of(const Partition& p, const std::vector<double>& premises,
                                        std::size_t i);

}  // namespace learn

#endif  // LEARN_PARTITION_HPP
