// minimise.cpp — the NLopt driver: normalised bounds, start, global stage, scan, multi-start,
// local stage.
#include "fit/minimise.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <nlopt.hpp>

namespace fit {

namespace {

// By name over NLopt's own list: nlopt_algorithm_from_string answers −1 for an unknown name,
// which is not a value of the enum in C++ (undefined behaviour to load).
nlopt::algorithm algorithm_of(const std::string& name) {
  for (int i = 0; i < NLOPT_NUM_ALGORITHMS; ++i) {
    const auto a = static_cast<nlopt_algorithm>(i);
    if (name == nlopt_algorithm_to_string(a)) return static_cast<nlopt::algorithm>(a);
  }
  throw FitError("unknown NLopt algorithm " + name);
}

long levels(const Parameter& p) {
  return static_cast<long>(std::floor((p.upper - p.lower) / p.resolution + 1e-9));
}

double grid_point(const Parameter& p, long k) {
  return to_unit(p, std::min(p.upper, p.lower + static_cast<double>(k) * p.resolution));
}

class Driver {
 public:
  Driver(const std::vector<Parameter>& parameters, const Stages& stages, const Objective& objective,
         const Observer& observer, Minimum& m)
      : p_(parameters), stages_(stages), objective_(objective), observer_(observer), m_(m) {}

  double evaluate(const std::vector<double>& u, const std::string& stage) {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) x[i] = to_value(p_[i], u[i]);
    return evaluate(u, x, stage);
  }

  // x given: the start point is evaluated at the exact start values (the unit round trip may
  // move a log-scale value by an ulp).
  double evaluate(const std::vector<double>& u, const std::vector<double>& x,
                  const std::string& stage) {
    const double cost = objective_(x);
    const bool improved = evals_ == 0 || cost < m_.best_cost;
    if (improved) {
      m_.best = x;
      m_.best_cost = cost;
      best_u_ = u;
    }
    if (observer_) observer_(Step{evals_, stage, &x, cost, m_.best_cost, improved});
    ++evals_;
    return cost;
  }

  // From the best point so far, or from `from`; the local settings unless a global stage. With
  // hold_resolved, a local stage moves only the continuous parameters (NLopt sees those alone).
  void stage(const std::string& algorithm, int max_evals, const std::string& name,
             const std::vector<double>* from = nullptr) {
    const bool global = name == "global";
    std::vector<double> full = from ? *from : best_u_;
    std::vector<std::size_t> moving;
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (global || !stages_.hold_resolved || !(p_[i].resolution > 0.0)) moving.push_back(i);
    if (moving.empty()) {  // every parameter resolved and held: nothing for NLopt to move
      m_.stop_reasons.push_back(name + " " + algorithm + ": nothing to move");
      return;
    }
    const std::size_t n = moving.size();
    nlopt::opt opt(algorithm_of(algorithm), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(max_evals);
    if (!global) {
      opt.set_xtol_rel(stages_.xtol_rel);
      opt.set_initial_step(stages_.initial_step);
    }
    struct Context {
      Driver* driver;
      const std::string* stage;
      std::vector<double>* full;
      const std::vector<std::size_t>* moving;
    } context{this, &name, &full, &moving};
    opt.set_min_objective(
        [](const std::vector<double>& v, std::vector<double>&, void* data) {
          auto* c = static_cast<Context*>(data);
          try {
            for (std::size_t j = 0; j < v.size(); ++j) (*c->full)[(*c->moving)[j]] = v[j];
            return c->driver->evaluate(*c->full, *c->stage);
          } catch (...) {  // NLopt would turn it into its own error: keep it, stop, rethrow
            c->driver->failure_ = std::current_exception();
            throw nlopt::forced_stop();
          }
        },
        &context);
    std::vector<double> v(n);
    for (std::size_t j = 0; j < n; ++j) v[j] = full[moving[j]];
    double f = 0.0;
    std::string reason;
    try {
      reason = nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(v, f)));
    } catch (const nlopt::roundoff_limited&) {
      reason = "ROUNDOFF_LIMITED";
    } catch (const nlopt::forced_stop&) {
      reason = "FORCED_STOP";
    }
    if (failure_) std::rethrow_exception(failure_);
    m_.stop_reasons.push_back(name + " " + algorithm + ": " + reason);
  }

  // Each parameter with a resolution, in turn, at every point of its grid from the best point so
  // far: a cost that changes in steps along it has no slope for a local stage to follow, and
  // its best step may lie across the range from the current one.
  void scan() {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (!(p_[i].resolution > 0.0)) continue;
      for (long k = 0; k <= levels(p_[i]); ++k) {
        std::vector<double> u = best_u_;
        u[i] = grid_point(p_[i], k);
        evaluate(u, "scan");
      }
    }
    m_.stop_reasons.push_back("scan of the resolved parameters: done");
  }

  // Every point of the resolved parameters' joint grid, the others at the best point so far.
  void scan_jointly() {
    std::vector<std::size_t> resolved;
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_[i].resolution > 0.0) resolved.push_back(i);
    const std::vector<double> from = best_u_;
    std::vector<long> k(resolved.size(), 0);
    grid_.clear();
    for (std::size_t carry = 0; carry < resolved.size();) {
      std::vector<double> u = from;
      for (std::size_t j = 0; j < resolved.size(); ++j)
        u[resolved[j]] = grid_point(p_[resolved[j]], k[j]);
      grid_.push_back({u, evaluate(u, "scan")});
      for (carry = 0; carry < resolved.size(); ++carry) {  // the next point, odometer-wise
        if (++k[carry] <= levels(p_[resolved[carry]])) break;
        k[carry] = 0;
      }
    }
    m_.stop_reasons.push_back("joint scan of the resolved parameters: done");
    if (stages_.scan_starts > 1) multistart(resolved);
  }

  // Short local stages from the joint scan's best basins (each a grid point no worse than any
  // of its neighbours one step away in every resolved parameter), the best first; the local
  // stage then continues from the best point any of them found.
  void multistart(const std::vector<std::size_t>& resolved) {
    std::vector<long> stride(resolved.size(), 1);  // grid_ is odometer-ordered, first fastest
    for (std::size_t j = 1; j < resolved.size(); ++j)
      stride[j] = stride[j - 1] * (levels(p_[resolved[j - 1]]) + 1);
    std::vector<std::size_t> basins;
    for (std::size_t i = 0; i < grid_.size(); ++i)
      if (is_basin(i, resolved, stride)) basins.push_back(i);
    std::stable_sort(basins.begin(), basins.end(),
                     [&](std::size_t a, std::size_t b) { return grid_[a].cost < grid_[b].cost; });
    basins.resize(std::min(basins.size(), static_cast<std::size_t>(stages_.scan_starts)));
    for (std::size_t b = 0; b < basins.size(); ++b) {
      const std::vector<double> from = grid_[basins[b]].u;
      stage(stages_.algorithm, stages_.start_evals, "multistart", &from);
      m_.stop_reasons.back() +=
          " (basin " + std::to_string(b + 1) + " of " + std::to_string(basins.size()) + ")";
    }
  }

  // Whether grid point i costs no more than each neighbour (every offset in {−1, 0, 1} of each
  // resolved index, within the grid).
  bool is_basin(std::size_t i, const std::vector<std::size_t>& resolved,
                const std::vector<long>& stride) const {
    const std::size_t r = resolved.size();
    std::vector<long> index(r);
    for (std::size_t j = 0; j < r; ++j)
      index[j] = (static_cast<long>(i) / stride[j]) % (levels(p_[resolved[j]]) + 1);
    std::vector<int> offset(r, -1);
    for (std::size_t carry = 0; carry < r;) {
      long neighbour = 0;
      bool inside = true;
      for (std::size_t j = 0; j < r; ++j) {
        const long n = index[j] + offset[j];
        inside = inside && n >= 0 && n <= levels(p_[resolved[j]]);
        neighbour += n * stride[j];
      }
      if (inside && grid_[static_cast<std::size_t>(neighbour)].cost < grid_[i].cost) return false;
      for (carry = 0; carry < r; ++carry) {
        if (++offset[carry] <= 1) break;
        offset[carry] = -1;
      }
    }
    return true;
  }

  void start() {
    std::vector<double> u;
    for (const Parameter& p : p_) {
      m_.start.push_back(p.start);
      u.push_back(to_unit(p, p.start));
    }
    m_.start_cost = evaluate(u, m_.start, "start");
  }

  int evals() const noexcept { return evals_; }

 private:
  const std::vector<Parameter>& p_;
  const Stages& stages_;
  const Objective& objective_;
  const Observer& observer_;
  Minimum& m_;
  std::vector<double> best_u_;
  struct GridPoint {
    std::vector<double> u;
    double cost;
  };
  std::vector<GridPoint> grid_;  ///< the last joint scan's points
  int evals_ = 0;
  std::exception_ptr failure_;
};

}  // namespace

Minimum minimise(const std::vector<Parameter>& parameters, const Stages& stages,
                 const Objective& objective, const Observer& observer) {
  check(parameters);
  if (!stages.global_algorithm.empty()) algorithm_of(stages.global_algorithm);
  algorithm_of(stages.algorithm);
  if (stages.scan_starts < 1) throw FitError("scan_starts must be at least 1");
  if (stages.scan_starts > 1 && !(stages.scan_resolved && stages.scan_jointly))
    throw FitError(
        "a multi-start (scan_starts > 1) starts from the joint scan's basins: "
        "it needs scan_resolved and scan_jointly");
  Minimum m;
  nlopt::srand(stages.seed);
  Driver d(parameters, stages, objective, observer, m);
  d.start();
  if (!stages.global_algorithm.empty() && stages.global_evals > 0)
    d.stage(stages.global_algorithm, stages.global_evals, "global");
  if (stages.scan_resolved) stages.scan_jointly ? d.scan_jointly() : d.scan();
  if (stages.max_evals > 0) d.stage(stages.algorithm, stages.max_evals, "local");
  m.evals = d.evals() - 1;
  return m;
}

}  // namespace fit
