#include "learn/hybrid.hpp"

#include <cmath>
#include <limits>

#include "fit/levenberg_marquardt.hpp"
#include "fit/linear_least_squares.hpp"

namespace learn {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The regressors of every sample: w̄_r·x_i and w̄_r for each rule.
fit::Matrix regressors(const Partition& p, const std::vector<double>& premises, const Data& d) {
  const std::vector<double> w = rule_weights(p, premises, d);
  const std::size_t n = d.inputs, rules = p.rules();
  fit::Matrix a(d.size(), p.regressors(n));
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double* x = d.x.data() + k * n;
    for (std::size_t r = 0; r < rules; ++r) {
      const double wr = w[k * rules + r];
      for (std::size_t i = 0; i < n; ++i) a(k, r * (n + 1) + i) = wr * x[i];
      a(k, r * (n + 1) + n) = wr;
    }
  }
  return a;
}

// One affine law y = Σ b_i x_i + b_0 over all the data, repeated for every rule: the prior.
Consequents global_law(const Partition& p, const Data& d) {
  const std::size_t n = d.inputs;
  fit::Matrix a(d.size(), n + 1);
  for (std::size_t k = 0; k < d.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) a(k, i) = d.x[k * n + i];
    a(k, n) = 1.0;
  }
  const Consequents law = fit::linear_least_squares(a, d.y).x;
  Consequents prior;
  for (const std::vector<double>& l : law) {
    std::vector<double> c;
    for (std::size_t r = 0; r < p.rules(); ++r) c.insert(c.end(), l.begin(), l.end());
    prior.push_back(c);
  }
  return prior;
}

std::vector<double> residuals(const Partition& p, const std::vector<double>& premises,
                              const Data& d, double rank_tolerance) {
  const Consequents c = fit_consequents(p, premises, d, rank_tolerance);
  const std::vector<std::vector<double>> y = predict(p, premises, c, d);
  std::vector<double> r;
  r.reserve(d.size() * d.y.size());
  for (std::size_t o = 0; o < d.y.size(); ++o)
    for (std::size_t k = 0; k < d.size(); ++k) r.push_back(d.y[o][k] - y[o][k]);
  return r;
}

}  // namespace

std::vector<double> rule_weights(const Partition& p, const std::vector<double>& premises,
                                 const Data& d) {
  const std::size_t n = p.inputs.size(), rules = p.rules();
  if (d.inputs < n)
    throw fit::FitError("the data have " + std::to_string(d.inputs) + " inputs, the partition " +
                        std::to_string(n));
  std::vector<std::vector<tsk::Term<double>>> terms;
  for (std::size_t i = 0; i < n; ++i) terms.push_back(terms_of(p, premises, i));
  std::vector<double> w(d.size() * rules);
  std::vector<double> mu;
  for (std::size_t k = 0; k < d.size(); ++k) {
    double* row = w.data() + k * rules;
    for (std::size_t r = 0; r < rules; ++r) row[r] = 1.0;
    std::size_t stride = rules;  // the first input varies slowest over the rule index
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t count = terms[i].size();
      stride /= count;
      mu.clear();
      for (const tsk::Term<double>& t : terms[i])
        mu.push_back(tsk::membership(t, d.x[k * d.inputs + i]));
      for (std::size_t r = 0; r < rules; ++r) row[r] *= mu[(r / stride) % count];
    }
    double sum = 0.0;
    for (std::size_t r = 0; r < rules; ++r) sum += row[r];
    if (!(sum > 0.0))
      throw fit::FitError("no rule fires at sample " + std::to_string(k) +
                          ": the partition must cover the data");
    for (std::size_t r = 0; r < rules; ++r) row[r] /= sum;
  }
  return w;
}

Consequents fit_consequents(const Partition& p, const std::vector<double>& premises, const Data& d,
                            double rank_tolerance) {
  return fit::linear_least_squares(regressors(p, premises, d), d.y, global_law(p, d),
                                   {rank_tolerance})
      .x;
}

std::vector<std::vector<double>> predict(const Partition& p, const std::vector<double>& premises,
                                         const Consequents& c, const Data& d) {
  const fit::Matrix a = regressors(p, premises, d);
  std::vector<std::vector<double>> y(c.size(), std::vector<double>(d.size(), 0.0));
  for (std::size_t o = 0; o < c.size(); ++o)
    for (std::size_t k = 0; k < d.size(); ++k)
      for (std::size_t j = 0; j < a.cols; ++j) y[o][k] += a(k, j) * c[o][j];
  return y;
}

double rmse(const std::vector<std::vector<double>>& predicted, const Data& d) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t o = 0; o < d.y.size(); ++o) {
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double e = d.y[o][k] - predicted[o][k];
      sum += e * e;
      ++count;
    }
  }
  return count == 0 ? kNaN : std::sqrt(sum / static_cast<double>(count));
}

Learned learn(const Partition& p, const std::vector<double>& start, const Data& train,
              const Data& validation, const Options& o) {
  Learned out;
  out.partition = p;
  out.inputs = train.inputs;
  const bool validate = validation.size() > 0;
  auto record = [&](int epoch, const std::vector<double>& premises) {
    const Consequents c = fit_consequents(p, premises, train, o.rank_tolerance);
    Epoch e{epoch, rmse(predict(p, premises, c, train), train),
            validate ? rmse(predict(p, premises, c, validation), validation) : kNaN};
    out.history.push_back(e);
    // The kept epoch: the best on validation, or the last one without validation data.
    if (epoch == 0 || !validate || e.validation_rmse < out.validation_rmse) {
      out.best_epoch = epoch;
      out.premises = premises;
      out.consequents = c;
      out.train_rmse = e.train_rmse;
      out.validation_rmse = e.validation_rmse;
    }
    return epoch - out.best_epoch < o.patience;
  };
  record(0, start);
  if (!o.learn_premises || o.max_epochs <= 0) {
    out.stop_reason = "premises fixed";
    return out;
  }
  fit::MarquardtOptions lm;
  lm.max_iterations = o.max_epochs;
  const fit::MarquardtResult r = fit::levenberg_marquardt(
      premise_parameters(p, start),
      [&](const std::vector<double>& x) { return residuals(p, x, train, o.rank_tolerance); }, lm,
      [&](const fit::MarquardtStep& s) { return record(s.iteration, *s.x); });
  out.stop_reason = r.stop_reason == "observer" ? "early stopping" : r.stop_reason;
  return out;
}

}  // namespace learn
