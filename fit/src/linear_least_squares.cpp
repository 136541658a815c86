#include "fit/linear_least_squares.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "fit/parameter.hpp"

namespace fit {

namespace {

void require_finite(const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw FitError(what + " entry " + std::to_string(i) + " is not finite");
}

// The prior of right-hand side j (zeros when none is given).
Eigen::VectorXd prior_of(const std::vector<std::vector<double>>& prior, std::size_t j,
                         Eigen::Index n) {
  if (prior.empty()) return Eigen::VectorXd::Zero(n);
  if (prior[j].size() != static_cast<std::size_t>(n))
    throw FitError("a prior needs one value per unknown");
  require_finite(prior[j], "prior");
  return Eigen::Map<const Eigen::VectorXd>(prior[j].data(), n);
}

}  // namespace

LinearSolution linear_least_squares(const Matrix& a, const std::vector<std::vector<double>>& b,
                                    const std::vector<std::vector<double>>& prior,
                                    const LinearOptions& options) {
  if (a.cols == 0 || a.values.size() != a.rows * a.cols)
    throw FitError("the least-squares matrix is empty or misshapen");
  if (!prior.empty() && prior.size() != b.size())
    throw FitError("one prior per right-hand side, or none");
  if (!(options.ridge >= 0.0) || !std::isfinite(options.ridge))
    throw FitError("the ridge must be finite and not negative");
  require_finite(a.values, "matrix");
  const auto m = static_cast<Eigen::Index>(a.rows);
  const auto n = static_cast<Eigen::Index>(a.cols);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> am(a.values.data(), m, n);
  const bool ridge = options.ridge > 0.0;
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  double root_lambda = 0.0;
  Eigen::MatrixXd system;
  if (ridge) {
    // [A; √λ·I] in A's own units: λ is defined on them, and the stack has full column rank.
    const Eigen::MatrixXd dense = am;
    root_lambda = std::sqrt(options.ridge * dense.squaredNorm() / static_cast<double>(n));
    system.resize(m + n, n);
    system.topRows(m) = dense;
    system.bottomRows(n) = root_lambda * Eigen::MatrixXd::Identity(n, n);
  } else {
    // Unit-norm columns: the rank decision and the "closest" metric do not depend on units.
    scale = am.colwise().norm().transpose();
    for (Eigen::Index j = 0; j < n; ++j) scale(j) = scale(j) > 0.0 ? 1.0 / scale(j) : 1.0;
    system = am * scale.asDiagonal();
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(options.rank_tolerance);
  cod.compute(system);
  LinearSolution out;
  out.rank = static_cast<std::size_t>(cod.rank());
  for (std::size_t j = 0; j < b.size(); ++j) {
    if (b[j].size() != a.rows)
      throw FitError("right-hand side " + std::to_string(j) + " has " +
                     std::to_string(b[j].size()) + " values for " + std::to_string(a.rows) +
                     " observations");
    require_finite(b[j], "right-hand side");
    const Eigen::VectorXd x0 = prior_of(prior, j, n);
    const Eigen::Map<const Eigen::VectorXd> bj(b[j].data(), m);
    Eigen::VectorXd x;
    if (ridge) {
      Eigen::VectorXd rhs(m + n);
      rhs.head(m) = bj;
      rhs.tail(n) = root_lambda * x0;
      x = cod.solve(rhs);
    } else {
      const Eigen::VectorXd r = bj - am * x0;
      // The minimum-norm correction, in the scaled unknowns: nothing along undetermined
      // directions.
      x = x0 + scale.asDiagonal() * cod.solve(r);
    }
    out.x.emplace_back(x.data(), x.data() + n);
  }
  return out;
}

}  // namespace fit
