// infer/unknowns.hpp — the bench quantities the paper's figures are asked to pin down, each
// with a prior range and the range's physical source (docs/infer.md, "Priors").
//
// The ranges are absolute, not built around the start bench: they say what a two-motor bar of
// the paper's kind (A2212-class motors, 10-inch propellers, 30 A ESCs, an MPU6050, a bar of
// about half a metre) can be, whatever bench the search starts from. The start bench gives the
// start values (clamped into the ranges) and every key that is not inferred.
#ifndef INFER_UNKNOWNS_HPP
#define INFER_UNKNOWNS_HPP

#include <functional>
#include <string>
#include <vector>

#include "fit/parameter.hpp"
#include "sim/config.hpp"

namespace infer {

struct Unknown {
  fit::Parameter prior;  ///< name, range, log scale, start, source
  std::string unit;
  std::vector<std::string> keys;  ///< the bench keys it sets
  std::function<void(sim::SimConfig& c, double value)> apply;
  std::function<double(const sim::SimConfig& c)> value;  ///< its value in a bench
};

/// The unknowns, starting from `start`'s values (clamped into each prior).
std::vector<Unknown> unknowns(const sim::SimConfig& start);

/// `c` with every unknown set to its value in `x` (one per unknown, in order).
void apply(const std::vector<Unknown>& unknowns, const std::vector<double>& x, sim::SimConfig& c);

/// The unknown called `name` (throws std::invalid_argument naming the known ones when there is
/// none).
const Unknown& find(const std::vector<Unknown>& unknowns, const std::string& name);

}  // namespace infer

#endif  // INFER_UNKNOWNS_HPP
