// The learner generalises: on noisy samples of a law outside the model family it fits the
// validation samples to the noise level, not the training noise; and early stopping keeps the
// epoch of the best validation RMSE.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "learn/hybrid.hpp"

namespace {

// y = 50 + 20·tanh(x/5) ± 10·x/20 for the two rotors, plus Gaussian noise σ.
learn::Data noisy_law(std::size_t count, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-20.0, 20.0);
  std::normal_distribution<double> n(0.0, sigma);
  learn::Data d;
  d.inputs = 1;
  d.y.assign(2, {});
  for (std::size_t k = 0; k < count; ++k) {
    const double e = x(rng);
    d.x.push_back(e);
    d.y[0].push_back(50.0 + 20.0 * std::tanh(e / 5.0) + 0.5 * e + n(rng));
    d.y[1].push_back(50.0 - 20.0 * std::tanh(e / 5.0) - 0.5 * e + n(rng));
  }
  return d;
}

learn::Partition on_e(learn::Shape shape, int terms) {
  learn::Partition p;
  p.shape = shape;
  p.inputs.push_back({"e", -20.0, 20.0, terms});
  return p;
}

TEST(Generalisation, ValidationErrorAtTheNoiseLevel) {
  const double sigma = 0.5;
  const learn::Partition p = on_e(learn::Shape::Triangle, 5);
  const learn::Learned l = learn::learn(p, learn::uniform_premises(p), noisy_law(1500, sigma, 1),
                                        noisy_law(500, sigma, 2));
  EXPECT_GT(l.train_rmse, 0.9 * sigma);       // it does not fit the training noise
  EXPECT_LT(l.validation_rmse, 1.1 * sigma);  // and it fits the law
  // Learning the premises helped over the uniform partition.
  EXPECT_LT(l.validation_rmse, l.history.front().validation_rmse);
}

TEST(Generalisation, EarlyStoppingKeepsTheBestValidationEpoch) {
  // Many Gaussian terms, few samples: the training RMSE keeps falling, the validation does not.
  const learn::Partition p = on_e(learn::Shape::Gaussian, 12);
  learn::Options o;
  o.patience = 3;
  const learn::Learned l =
      learn::learn(p, learn::uniform_premises(p), noisy_law(80, 2.0, 3), noisy_law(80, 2.0, 4), o);
  ASSERT_GT(l.history.size(), 1u);
  const auto best = std::min_element(l.history.begin(), l.history.end(), [](auto& a, auto& b) {
    return a.validation_rmse < b.validation_rmse;
  });
  EXPECT_EQ(l.best_epoch, best->epoch);
  EXPECT_EQ(l.validation_rmse, best->validation_rmse);
  if (l.stop_reason == "early stopping") {
    EXPECT_EQ(static_cast<int>(l.history.size()) - 1, l.best_epoch + o.patience);
  }
  EXPECT_LT(l.history.back().train_rmse, l.history.front().train_rmse);
}

}  // namespace
