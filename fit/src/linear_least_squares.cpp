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

}  // namespace

LinearSolution linear_least_squares(const Matrix& a, const std::vector<std::vector<double>>& b,
                                    const std::vector<std::vector<double>>& prior,
                                    double rank_tolerance) {
  if (a.cols == 0 || a.values.size() != a.rows * a.cols)
    throw FitError("the least-squares matrix is empty or misshapen");
  if (!prior.empty() && prior.size() != b.size())
    throw FitError("one prior per right-hand side, or none");
  require_finite(a.values, "matrix");
  const auto m = static_cast<Eigen::Index>(a.rows);
  const auto n = static_cast<Eigen::Index>(a.cols);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> am(a.values.data(), m, n);
  // Unit-norm columns: the rank decision and the "closest" metric do not depend on units.
  Eigen::VectorXd scale = am.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j) scale(j) = scale(j) > 0.0 ? 1.0 / scale(j) : 1.0;
  const Eigen::MatrixXd scaled = am * scale.asDiagonal();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(rank_tolerance);
  cod.compute(scaled);
  LinearSolution out;
  out.rank = static_cast<std::size_t>(cod.rank());
  for (std::size_t j = 0; j < b.size(); ++j) {
    if (b[j].size() != a.rows)
      throw FitError("right-hand side " + std::to_string(j) + " has " +
                     std::to_string(b[j].size()) + " values for " + std::to_string(a.rows) +
                     " observations");
    require_finite(b[j], "right-hand side");
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    if (!prior.empty()) {
      if (prior[j].size() != a.cols) throw FitError("a prior needs one value per unknown");
      require_finite(prior[j], "prior");
      x0 = Eigen::Map<const Eigen::VectorXd>(prior[j].data(), n);
    }
    const Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(b[j].data(), m) - am * x0;
    // The minimum-norm correction, in the scaled unknowns: nothing along undetermined directions.
    const Eigen::VectorXd x = x0 + scale.asDiagonal() * cod.solve(r);
    out.x.emplace_back(x.data(), x.data() + n);
  }
  return out;
}

}  // namespace fit
