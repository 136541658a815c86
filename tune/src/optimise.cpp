// optimise.cpp — the tuner over the fitting layer's minimiser: the spec's parameters and stages,
// the evaluator's cost, and a log row (with the full evaluation kept at the best point).
#include "tune/optimise.hpp"

#include <cstdio>
#include <utility>

#include "fit/minimise.hpp"

namespace tune {

namespace {

std::vector<fit::Parameter> parameters_of(const Spec& spec) {
  std::vector<fit::Parameter> out;
  for (const Parameter& p : spec.parameters)
    out.push_back({p.key, p.lower, p.upper, p.log, p.start, spec.file});
  return out;
}

void append(std::string& s, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  s += buf;
}

}  // namespace

fit::Stages stages_of(const Spec& spec) {
  fit::Stages s;
  s.algorithm = spec.algorithm;
  s.global_algorithm = spec.global_algorithm;
  s.max_evals = spec.max_evals;
  s.global_evals = spec.global_evals;
  s.initial_step = spec.initial_step;
  s.xtol_rel = spec.xtol_rel;
  s.seed = spec.seed;
  return s;
}

TuneResult optimise(const Spec& spec, const Evaluator& evaluator, const Progress& progress) {
  TuneResult r;
  Evaluation last;
  const fit::Minimum m = fit::minimise(
      parameters_of(spec), stages_of(spec),
      [&](const std::vector<double>& x) {
        last = evaluator.evaluate(x);
        return last.cost;
      },
      [&](const fit::Step& step) {
        LogRow row{step.eval,    step.stage, last.cost,     last.objective,
                   last.penalty, step.best,  last.feasible, *step.x};
        if (step.improved) r.final = std::move(last);
        if (step.eval == 0) r.initial = r.final;
        r.log.push_back(row);
        if (progress) progress(row, step.improved);
      });
  r.start = m.start;
  r.best = m.best;
  r.evals = m.evals;
  r.stop_reasons = m.stop_reasons;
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
