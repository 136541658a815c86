// The two consequent fits of design.hpp and the curve gap.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "bicopter/diagnostic.hpp"
#include "design/design.hpp"
#include "fit/linear_least_squares.hpp"
#include "fit_detail.hpp"

namespace design {

namespace {

using detail::span_of;
using detail::TermSpan;

void set_line(sim::TskRule& r, int rotor, double slope, double offset, const RotorDesign& rd) {
  r.consequent[rotor][0] = offset;
  r.consequent[rotor][1] = slope;
  r.consequent[rotor][2] = rd.rate_pct_per_deg_s;
  r.consequent[rotor][3] = rd.integral_pct_per_deg_s;
}

sim::TskModel local_fit(const Design& d) {
  sim::TskModel m = d.header;
  for (sim::TskRule& r : m.rules) {
    const TermSpan s = span_of(r.term, m.input_min_deg, m.input_max_deg);
    for (int j = 0; j < 2; ++j) {
      const ControlCurve& c = d.rotor[j].curve;
      const double slope = c.secant_slope(s.lo, s.hi);  // 0 for a spike plateau
      set_line(r, j, slope, c.value(s.core) - slope * s.core, d.rotor[j]);
    }
  }
  return m;
}

// Normalised firing weights of every rule at every grid point (rows sum to 1).
Eigen::MatrixXd weights(const sim::TskModel& m, const std::vector<double>& grid,
                        const std::string& file) {
  const auto n = static_cast<Eigen::Index>(m.rules.size());
  Eigen::MatrixXd w(static_cast<Eigen::Index>(grid.size()), n);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double mu = tsk::membership(m.rules[static_cast<std::size_t>(i)].term, grid[k]);
      w(static_cast<Eigen::Index>(k), i) = mu;
      sum += mu;
    }
    if (!(sum > 0.0)) {
      throw bicopter::InputError({{{file, 1, 1},
                                   "no term covers e = " + std::to_string(grid[k]) +
                                       " deg: the layout must cover the whole input_range_deg"}});
    }
    w.row(static_cast<Eigen::Index>(k)) /= sum;
  }
  return w;
}

sim::TskModel least_squares_fit(const Design& d, const sim::TskModel& local,
                                const std::vector<double>& grid) {
  const Eigen::MatrixXd w = weights(local, grid, d.file);
  const Eigen::Index n = w.cols();
  const auto rows = static_cast<Eigen::Index>(grid.size());
  Eigen::MatrixXd a(rows, 2 * n);
  Eigen::MatrixXd b(rows, 2);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double e = grid[static_cast<std::size_t>(k)];
    a.block(k, 0, 1, n) = w.row(k) * e;
    a.block(k, n, 1, n) = w.row(k);
    for (int j = 0; j < 2; ++j) b(k, j) = d.rotor[j].curve.value(e);
  }
  Eigen::MatrixXd prior(2 * n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int j = 0; j < 2; ++j) {
      const auto& c = local.rules[static_cast<std::size_t>(i)].consequent[j];
      prior(i, j) = c[1];
      prior(n + i, j) = c[0];
    }
  }
  const Eigen::MatrixXd x = detail::regularised_solve(a, b, prior);
  sim::TskModel m = local;
  for (int j = 0; j < 2; ++j) {
    for (Eigen::Index i = 0; i < n; ++i)
      set_line(m.rules[static_cast<std::size_t>(i)], j, x(i, j), x(n + i, j), d.rotor[j]);
  }
  return m;
}

}  // namespace

detail::TermSpan detail::span_of(const tsk::Term<double>& t, double min, double max) {
  if (t.shape == tsk::Shape::Triangle) return {t.b, std::max(t.a, min), std::min(t.c, max)};
  const double lo = std::clamp(t.b, min, max);
  const double hi = std::clamp(t.c, min, max);
  return {0.5 * (lo + hi), lo, hi};
}

Eigen::MatrixXd detail::regularised_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                          const Eigen::MatrixXd& prior) {
  fit::Matrix am(static_cast<std::size_t>(a.rows()), static_cast<std::size_t>(a.cols()));
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      am(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = a(r, c);
  std::vector<std::vector<double>> rhs, priors;
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    rhs.emplace_back(b.col(j).data(), b.col(j).data() + b.rows());
    priors.emplace_back(prior.col(j).data(), prior.col(j).data() + prior.rows());
  }
  fit::LinearOptions ridge;
  ridge.ridge = 1e-10;
  const fit::LinearSolution s = fit::linear_least_squares(am, rhs, priors, ridge);
  Eigen::MatrixXd x(a.cols(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    x.col(j) = Eigen::Map<const Eigen::VectorXd>(s.x[static_cast<std::size_t>(j)].data(), a.cols());
  return x;
}

const char* to_string(FitMethod m) noexcept {
  return m == FitMethod::Local ? "local" : "least_squares";
}

double realised(const sim::TskModel& m, int rotor, double e) noexcept {
  double num = 0.0;
  double den = 0.0;
  for (const sim::TskRule& r : m.rules) {
    const double mu = tsk::membership(r.term, e);
    num += mu * (r.consequent[rotor][0] + r.consequent[rotor][1] * e);
    den += mu;
  }
  return den > 0.0 ? num / den : 0.0;
}

std::vector<double> design_grid(const Design& d) {
  const double lo = d.header.input_min_deg;
  const double hi = d.header.input_max_deg;
  const auto steps = static_cast<std::size_t>(std::ceil((hi - lo) / d.grid_step_deg - 1e-9));
  std::vector<double> g;
  g.reserve(steps + 1);
  for (std::size_t k = 0; k < steps; ++k)
    g.push_back(lo + static_cast<double>(k) * d.grid_step_deg);
  g.push_back(hi);
  return g;
}

CurveGap curve_gap(const sim::TskModel& m, int rotor, const ControlCurve& c,
                   const std::vector<double>& grid) {
  CurveGap gap;
  double sum = 0.0;
  for (double e : grid) {
    const double diff = std::abs(realised(m, rotor, e) - c.value(e));
    sum += diff * diff;
    if (diff > gap.max_pct) {
      gap.max_pct = diff;
      gap.max_at_deg = e;
    }
  }
  gap.rms_pct = grid.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(grid.size()));
  return gap;
}

DesignResult run_design(const Design& d) {
  const std::vector<double> grid = design_grid(d);
  const sim::TskModel local = local_fit(d);
  const sim::TskModel fitted = least_squares_fit(d, local, grid);
  DesignResult r;
  r.model = d.fit == FitMethod::Local ? local : fitted;
  r.local_model = local;
  r.least_squares_model = fitted;
  for (int j = 0; j < 2; ++j) {
    r.local_gap[j] = curve_gap(local, j, d.rotor[j].curve, grid);
    r.least_squares_gap[j] = curve_gap(fitted, j, d.rotor[j].curve, grid);
    r.gap[j] = d.fit == FitMethod::Local ? r.local_gap[j] : r.least_squares_gap[j];
  }
  return r;
}

}  // namespace design
