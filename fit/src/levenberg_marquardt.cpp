#include "fit/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "fit/least_squares.hpp"

namespace fit {

namespace {

class Problem {
 public:
  Problem(const std::vector<Parameter>& p, const ResidualFunction& r) : p_(p), r_(r) {}

  std::vector<double> values(const Eigen::VectorXd& u) const {
    std::vector<double> x(p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i)
      x[i] = to_value(p_[i], u(static_cast<Eigen::Index>(i)));
    return x;
  }

  Eigen::VectorXd residuals(const Eigen::VectorXd& u) {
    const std::vector<double> r = r_(values(u));
    ++evaluations;
    if (m_ == 0) {
      m_ = r.size();
      if (m_ < p_.size())
        throw FitError(std::to_string(m_) + " residuals cannot fit " + std::to_string(p_.size()) +
                       " parameters");
    }
    sum_of_squares(r, m_);  // checks the length and that every entry is finite
    return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(m_));
  }

  // ∂r/∂u by central differences, one-sided where a bound is closer than the step.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& u, const Eigen::VectorXd& r0, double h) {
    Eigen::MatrixXd j(r0.size(), u.size());
    for (Eigen::Index k = 0; k < u.size(); ++k) {
      Eigen::VectorXd hi = u, lo = u;
      hi(k) = std::min(u(k) + h, 1.0);
      lo(k) = std::max(u(k) - h, 0.0);
      const Eigen::VectorXd rh = hi(k) > u(k) ? residuals(hi) : r0;
      const Eigen::VectorXd rl = lo(k) < u(k) ? residuals(lo) : r0;
      j.col(k) = (rh - rl) / (hi(k) - lo(k));
    }
    return j;
  }

  int evaluations = 0;

 private:
  const std::vector<Parameter>& p_;
  const ResidualFunction& r_;
  std::size_t m_ = 0;
};

}  // namespace

MarquardtResult levenberg_marquardt(const std::vector<Parameter>& parameters,
                                    const ResidualFunction& residuals, const MarquardtOptions& o,
                                    const MarquardtObserver& observer) {
  check(parameters);
  Problem problem(parameters, residuals);
  const auto n = static_cast<Eigen::Index>(parameters.size());
  Eigen::VectorXd u(n);
  MarquardtResult out;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Parameter& p = parameters[static_cast<std::size_t>(i)];
    out.start.push_back(p.start);
    u(i) = to_unit(p, p.start);
  }
  Eigen::VectorXd r = problem.residuals(u);
  double cost = r.squaredNorm();
  out.start_cost = cost;
  double lambda = o.initial_damping;
  out.stop_reason = "max_iterations";
  bool fresh = true;  // the Jacobian belongs to the current point
  Eigen::MatrixXd j;
  while (out.iterations < o.max_iterations) {
    if (fresh) j = problem.jacobian(u, r, o.difference_step);
    fresh = false;
    // The step solves the square n × n system (JᵀJ + λ·D)·δ = −Jᵀr by LDLT: a linear system, not
    // a second least-squares fit (so not fit::linear_least_squares). Its rounding only shapes a
    // trial point, which LM keeps only when it lowers the cost.
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * r;
    Eigen::MatrixXd a = jtj;
    // Marquardt's scaling, with a floor so a parameter the residuals ignore still gets a step.
    const double floor = 1e-12 * std::max(jtj.diagonal().maxCoeff(), 1e-300);
    for (Eigen::Index i = 0; i < n; ++i) a(i, i) += lambda * std::max(jtj(i, i), floor);
    const Eigen::VectorXd delta = a.ldlt().solve(-g);
    const Eigen::VectorXd trial = (u + delta).cwiseMax(0.0).cwiseMin(1.0);
    const double step = (trial - u).norm();
    if (step < o.step_tolerance) {
      out.stop_reason = "step_tolerance";
      break;
    }
    const Eigen::VectorXd rt = problem.residuals(trial);
    const double trial_cost = rt.squaredNorm();
    if (trial_cost < cost) {
      const double decrease = (cost - trial_cost) / std::max(cost, 1e-300);
      u = trial;
      r = rt;
      cost = trial_cost;
      lambda = std::max(lambda / 3.0, 1e-12);
      fresh = true;
      ++out.iterations;
      const std::vector<double> x = problem.values(u);
      if (observer && !observer(MarquardtStep{out.iterations, &x, cost, lambda})) {
        out.stop_reason = "observer";
        break;
      }
      if (decrease < o.cost_tolerance) {
        out.stop_reason = "cost_tolerance";
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e12) {
        out.stop_reason = "damping_limit";
        break;
      }
    }
  }
  out.best = problem.values(u);
  out.best_cost = cost;
  out.evaluations = problem.evaluations;
  return out;
}

}  // namespace fit
