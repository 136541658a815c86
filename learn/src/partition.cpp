#include "learn/partition.hpp"

#include <cmath>
#include <limits>

namespace learn {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double spacing(const InputPartition& in) { return (in.max - in.min) / (in.terms - 1); }

// Where input i's parameters start in the premise vector.
std::size_t offset_of(const Partition& p, std::size_t i) {
  const std::size_t per_term = p.shape == Shape::Gaussian ? 2 : 1;
  std::size_t k = 0;
  for (std::size_t j = 0; j < i; ++j) k += per_term * static_cast<std::size_t>(p.inputs[j].terms);
  return k;
}

}  // namespace

const char* to_string(Shape s) noexcept { return s == Shape::Triangle ? "triangle" : "gaussian"; }

std::size_t Partition::rules() const {
  std::size_t n = 1;
  for (const InputPartition& in : inputs) n *= static_cast<std::size_t>(in.terms);
  return n;
}

std::size_t Partition::premise_count() const { return offset_of(*this, inputs.size()); }

std::size_t Partition::regressors(std::size_t consequent_inputs) const {
  return rules() * (consequent_inputs + 1);
}

std::vector<double> uniform_premises(const Partition& p) {
  std::vector<double> x;
  for (const InputPartition& in : p.inputs) {
    for (int t = 0; t < in.terms; ++t) x.push_back(in.min + t * spacing(in));
    // σ with neighbours crossing at ½: exp(−(s/2)²/(2σ²)) = ½.
    if (p.shape == Shape::Gaussian)
      x.insert(x.end(), static_cast<std::size_t>(in.terms),
               spacing(in) / (2.0 * std::sqrt(2.0 * std::log(2.0))));
  }
  return x;
}

std::vector<fit::Parameter> premise_parameters(const Partition& p,
                                               const std::vector<double>& start) {
  std::vector<fit::Parameter> out;
  for (std::size_t i = 0; i < p.inputs.size(); ++i) {
    const InputPartition& in = p.inputs[i];
    const double s = spacing(in);
    const std::size_t k = offset_of(p, i);
    const char* centre = p.shape == Shape::Triangle ? ".peak" : ".mean";
    for (int t = 0; t < in.terms; ++t) {
      const double c = start[k + static_cast<std::size_t>(t)];
      out.push_back({in.name + centre + std::to_string(t), c - 0.45 * s, c + 0.45 * s, false, c,
                     "0.45 of the initial spacing around the start"});
    }
    if (p.shape == Shape::Gaussian) {
      for (int t = 0; t < in.terms; ++t) {
        const double sigma = start[k + static_cast<std::size_t>(in.terms + t)];
        out.push_back({in.name + ".sigma" + std::to_string(t), 0.1 * s, 2.0 * s, true, sigma,
                       "0.1 to 2 initial spacings"});
      }
    }
  }
  return out;
}

std::vector<tsk::Term<double>> terms_of(const Partition& p, const std::vector<double>& x,
                                        std::size_t i) {
  const InputPartition& in = p.inputs[i];
  const std::size_t k = offset_of(p, i);
  const auto n = static_cast<std::size_t>(in.terms);
  const double* c = x.data() + k;
  std::vector<tsk::Term<double>> terms;
  for (std::size_t t = 0; t < n; ++t) {
    tsk::Term<double> term;
    if (p.shape == Shape::Gaussian) {
      term.shape = tsk::Shape::Gaussian;
      term.a = c[t];
      term.b = c[n + t];
    } else if (t == 0) {
      term.shape = tsk::Shape::Trapezoid;  // open left shoulder, as fuzzylite writes one
      term.a = -kInf, term.b = -kInf, term.c = c[0], term.d = c[1];
    } else if (t + 1 == n) {
      term.shape = tsk::Shape::Trapezoid;
      term.a = c[t - 1], term.b = c[t], term.c = kInf, term.d = kInf;
    } else {
      term.shape = tsk::Shape::Triangle;
      term.a = c[t - 1], term.b = c[t], term.c = c[t + 1];
    }
    terms.push_back(term);
  }
  return terms;
}

}  // namespace learn
