#include "fit/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Dense>

namespace fit {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::VectorXd checked(const std::vector<double>& r, Eigen::Index m) {
  if (static_cast<Eigen::Index>(r.size()) != m)
    throw FitError("the residual function returned " + std::to_string(r.size()) +
                   " residuals, expected " + std::to_string(m));
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isfinite(r[i])) throw FitError("residual " + std::to_string(i) + " is not finite");
  return Eigen::Map<const Eigen::VectorXd>(r.data(), m);
}

Eigen::VectorXd evaluate(const ResidualFunction& residuals, const std::vector<double>& x,
                         Eigen::Index m) {
  return checked(residuals(x), m);
}

}  // namespace

Uncertainty uncertainty(const std::vector<Parameter>& parameters, const std::vector<double>& x,
                        const ResidualFunction& residuals, const UncertaintyOptions& options) {
  check(parameters);
  const auto p = static_cast<Eigen::Index>(parameters.size());
  if (static_cast<Eigen::Index>(x.size()) != p)
    throw FitError("the point has " + std::to_string(x.size()) + " values for " +
                   std::to_string(p) + " parameters");
  const std::vector<double> r0v = residuals(x);
  const auto m = static_cast<Eigen::Index>(r0v.size());
  if (m <= p)
    throw FitError(std::to_string(m) + " residuals leave no degree of freedom for " +
                   std::to_string(p) + " parameters");
  const Eigen::VectorXd r0 = checked(r0v, m);

  // J scaled by each range: column j is ∂r/∂(x_j/range_j).
  Eigen::MatrixXd js(m, p);
  Eigen::VectorXd range(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Parameter& q = parameters[k];
    range(j) = q.upper - q.lower;
    const double h = std::max(options.step * range(j), 2.0 * q.resolution);
    std::vector<double> lo = x, hi = x;
    hi[k] = std::min(x[k] + h, q.upper);
    lo[k] = std::max(x[k] - h, q.lower);
    const Eigen::VectorXd rh = hi[k] > x[k] ? evaluate(residuals, hi, m) : r0;
    const Eigen::VectorXd rl = lo[k] < x[k] ? evaluate(residuals, lo, m) : r0;
    js.col(j) = (rh - rl) / ((hi[k] - lo[k]) / range(j));
  }

  Uncertainty u;
  u.residuals = static_cast<int>(m);
  u.sum_of_squares = r0.squaredNorm();
  u.sigma2 = u.sum_of_squares / static_cast<double>(m - p);

  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd v = svd.matrixV();
  const double s_max = s(0);
  std::vector<bool> identified(static_cast<std::size_t>(p), true);
  Eigen::VectorXd inv_s2 = Eigen::VectorXd::Zero(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const double rel = s_max > 0.0 ? s(k) / s_max : 0.0;
    Eigen::Index dominant = 0;
    v.col(k).cwiseAbs().maxCoeff(&dominant);
    u.directions.push_back({s(k), rel, parameters[static_cast<std::size_t>(dominant)].name,
                            v(dominant, k) * v(dominant, k)});
    if (rel >= options.rank_tolerance) {
      inv_s2(k) = 1.0 / (s(k) * s(k));
    } else {
      for (Eigen::Index j = 0; j < p; ++j)
        if (v(j, k) * v(j, k) > 0.1) identified[static_cast<std::size_t>(j)] = false;
    }
  }
  // cov(x) = σ² · D · V · S⁻² · Vᵀ · D over the identified directions.
  const Eigen::MatrixXd cov = u.sigma2 * range.asDiagonal() *
                              (v * inv_s2.asDiagonal() * v.transpose()) * range.asDiagonal();

  u.covariance.assign(static_cast<std::size_t>(p),
                      std::vector<double>(static_cast<std::size_t>(p)));
  u.correlation = u.covariance;
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto si = static_cast<std::size_t>(i);
    for (Eigen::Index j = 0; j < p; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      const bool both = identified[si] && identified[sj];
      u.covariance[si][sj] = both ? cov(i, j) : kInf;
      u.correlation[si][sj] = both ? cov(i, j) / std::sqrt(cov(i, i) * cov(j, j))
                                   : std::numeric_limits<double>::quiet_NaN();
    }
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const Parameter& q = parameters[si];
    Estimate e;
    e.name = q.name;
    e.value = x[si];
    e.identified = identified[si];
    e.sigma = e.identified ? std::sqrt(cov(i, i)) : kInf;
    e.relative_sigma = e.identified && e.value != 0.0 ? e.sigma / std::fabs(e.value) : kInf;
    e.at_bound = std::min(x[si] - q.lower, q.upper - x[si]) < 1e-3 * (q.upper - q.lower);
    for (Eigen::Index j = 0; j < p; ++j) {
      const double c = u.correlation[si][static_cast<std::size_t>(j)];
      if (j != i && std::isfinite(c) && std::fabs(c) > std::fabs(e.max_correlation)) {
        e.max_correlation = c;
        e.most_correlated = parameters[static_cast<std::size_t>(j)].name;
      }
    }
    u.estimates.push_back(e);
  }
  return u;
}

std::string table(const Uncertainty& u) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %14s %12s %9s  %s\n", "parameter", "value", "sigma",
                "sigma/|x|", "most correlated with");
  s += line;
  for (const Estimate& e : u.estimates) {
    const char* note = !e.identified ? "  (not identified)" : (e.at_bound ? "  (at bound)" : "");
    std::snprintf(line, sizeof line, "%-32s %14.6g %12.4g %8.2f%%  %s %+.3f%s\n", e.name.c_str(),
                  e.value, e.sigma, 100.0 * e.relative_sigma,
                  e.most_correlated.empty() ? "-" : e.most_correlated.c_str(), e.max_correlation,
                  note);
    s += line;
  }
  s += "\nsingular directions of the range-scaled Jacobian (s/s_max, dominant parameter):\n";
  for (const Direction& d : u.directions) {
    std::snprintf(line, sizeof line, "  %10.3e  %-32s (weight %.2f)\n", d.relative,
                  d.dominant.c_str(), d.dominant_weight);
    s += line;
  }
  return s;
}

}  // namespace fit
