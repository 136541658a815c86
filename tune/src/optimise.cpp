// optimise.cpp — the NLopt driver: normalised bounds, start, global and local stages.
#include "tune/optimise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlopt.hpp>

namespace tune {

namespace {

double to_value(const Parameter& p, double u) {
  const double x = p.log ? std::exp(std::log(p.lower) + u * (std::log(p.upper) - std::log(p.lower)))
                         : p.lower + u * (p.upper - p.lower);
  return std::clamp(x, p.lower, p.upper);  // exp/log may miss a bound by an ulp
}

double to_unit(const Parameter& p, double x) {
  const double u = p.log
                       ? (std::log(x) - std::log(p.lower)) / (std::log(p.upper) - std::log(p.lower))
                       : (x - p.lower) / (p.upper - p.lower);
  return std::clamp(u, 0.0, 1.0);
}

nlopt::algorithm algorithm_of(const std::string& name) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0) throw std::invalid_argument("unknown NLopt algorithm " + name);
  return static_cast<nlopt::algorithm>(a);
}

class Driver {
 public:
  Driver(const Spec& spec, const Evaluator& evaluator, const Progress& progress, TuneResult& r)
      : spec_(spec), evaluator_(evaluator), progress_(progress), r_(r) {}

  double evaluate(const std::vector<double>& u, const std::string& stage) {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) x[i] = to_value(spec_.parameters[i], u[i]);
    return evaluate(u, x, stage);
  }

  // x given: the start point is evaluated at the profile's exact values (the unit round trip
  // may move a log-scale value by an ulp).
  double evaluate(const std::vector<double>& u, const std::vector<double>& x,
                  const std::string& stage) {
    Evaluation e = evaluator_.evaluate(x);
    LogRow row{
        static_cast<int>(r_.log.size()), stage, e.cost, e.objective, e.penalty, 0.0, e.feasible, x};
    const bool improved = r_.log.empty() || e.cost < r_.final.cost;
    if (improved) {
      r_.best = x;
      best_u_ = u;
      r_.final = std::move(e);
    }
    row.best = r_.final.cost;
    r_.log.push_back(row);
    if (progress_) progress_(row, improved);
    return row.cost;
  }

  void stage(const std::string& algorithm, int max_evals, const std::string& name) {
    const std::size_t n = spec_.parameters.size();
    nlopt::opt opt(algorithm_of(algorithm), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(max_evals);
    if (name == "local") {
      opt.set_xtol_rel(spec_.xtol_rel);
      opt.set_initial_step(spec_.initial_step);
    }
    struct Context {
      Driver* driver;
      const std::string* stage;
    } context{this, &name};
    opt.set_min_objective(
        [](const std::vector<double>& u, std::vector<double>&, void* data) {
          auto* c = static_cast<Context*>(data);
          return c->driver->evaluate(u, *c->stage);
        },
        &context);
    std::vector<double> u = best_u_;
    double f = 0.0;
    std::string reason;
    try {
      reason = nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(u, f)));
    } catch (const nlopt::roundoff_limited&) {
      reason = "ROUNDOFF_LIMITED";
    } catch (const nlopt::forced_stop&) {
      reason = "FORCED_STOP";
    }
    r_.stop_reasons.push_back(name + " " + algorithm + ": " + reason);
  }

  void start() {
    std::vector<double> u;
    for (const Parameter& p : spec_.parameters) {
      r_.start.push_back(p.start);
      u.push_back(to_unit(p, p.start));
    }
    evaluate(u, r_.start, "start");
    r_.initial = r_.final;
  }

 private:
  const Spec& spec_;
  const Evaluator& evaluator_;
  const Progress& progress_;
  TuneResult& r_;
  std::vector<double> best_u_;
};

void append(std::string& s, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  s += buf;
}

}  // namespace

TuneResult optimise(const Spec& spec, const Evaluator& evaluator, const Progress& progress) {
  TuneResult r;
  nlopt::srand(spec.seed);
  Driver d(spec, evaluator, progress, r);
  d.start();
  if (!spec.global_algorithm.empty() && spec.global_evals > 0)
    d.stage(spec.global_algorithm, spec.global_evals, "global");
  if (spec.max_evals > 0) d.stage(spec.algorithm, spec.max_evals, "local");
  r.evals = static_cast<int>(r.log.size()) - 1;
  return r;
}

std::string log_csv(const Spec& spec, const TuneResult& r) {
  std::string s = "eval,stage,cost,objective,penalty,best_cost,feasible";
  for (const Parameter& p : spec.parameters) s += "," + p.key;
  s += '\n';
  for (const LogRow& row : r.log) {
    s += std::to_string(row.eval) + "," + row.stage;
    for (double v : {row.cost, row.objective, row.penalty, row.best}) append(s, v);
    s += row.feasible ? ",1" : ",0";
    for (double v : row.x) append(s, v);
    s += '\n';
  }
  return s;
}

}  // namespace tune
