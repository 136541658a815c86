// truth.hpp — a known TSK and its samples, for the learner's recovery tests.
#ifndef TESTS_LEARN_TRUTH_HPP
#define TESTS_LEARN_TRUTH_HPP

#include <random>

#include "learn/hybrid.hpp"

namespace learn_test {

/// Samples spread uniformly over each input's range widened by `margin` of it on both sides
/// (beyond the outer peaks: see learn/hybrid.hpp on what only such samples determine), with the
/// model's outputs plus Gaussian noise.
inline learn::Data samples_of(const learn::Partition& p, const std::vector<double>& premises,
                              const learn::Consequents& c, std::size_t count, double noise,
                              unsigned seed, double margin = 0.15) {
  std::mt19937_64 rng(seed);
  learn::Data d;
  d.inputs = p.inputs.size();
  for (std::size_t k = 0; k < count; ++k)
    for (const learn::InputPartition& in : p.inputs)
      d.x.push_back(std::uniform_real_distribution<double>(
          in.min - margin * (in.max - in.min), in.max + margin * (in.max - in.min))(rng));
  d.y = learn::predict(p, premises, c, d);
  std::normal_distribution<double> n(0.0, 1.0);
  for (auto& y : d.y)
    for (double& v : y) v += noise * n(rng);
  return d;
}

/// Consequents drawn at random: coefficients in [−3, 3], constants in [20, 80] (duty-% like).
inline learn::Consequents random_consequents(const learn::Partition& p, std::size_t outputs,
                                             unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> slope(-3.0, 3.0), level(20.0, 80.0);
  const std::size_t n = p.inputs.size();
  learn::Consequents c(outputs);
  for (auto& v : c)
    for (std::size_t r = 0; r < p.rules(); ++r) {
      for (std::size_t i = 0; i < n; ++i) v.push_back(slope(rng));
      v.push_back(level(rng));
    }
  return c;
}

/// The uniform premises moved by up to `fraction` of a spacing (inside the prior box at 0.45).
inline std::vector<double> shifted_premises(const learn::Partition& p, double fraction,
                                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-fraction, fraction);
  std::vector<double> x = learn::uniform_premises(p);
  const std::vector<fit::Parameter> box = learn::premise_parameters(p, x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double half = 0.5 * (box[i].upper - box[i].lower) / 0.45;  // one spacing (peaks)
    x[i] = box[i].log ? x[i] * (1.0 + u(rng)) : x[i] + u(rng) * half;
  }
  return x;
}

}  // namespace learn_test

#endif  // TESTS_LEARN_TRUTH_HPP
