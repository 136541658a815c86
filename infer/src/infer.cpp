#include "infer/infer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "bicopter/diagnostic.hpp"
#include "bicopter/report/experiment.hpp"
#include "infer/paper_controller.hpp"
#include "sim/bench_file.hpp"
#include "sim/metric_fields.hpp"
#include "sim/parallel.hpp"

namespace infer {

namespace {

// The scenario of experiment i on the candidate bench. The paper's 50 steps are repeats on its
// one rig: the batch keeps the candidate's physics and varies only the trial seeds (noise, ESC
// frame phase, calibration residuals); the Monte Carlo's randomisation would redraw the physics
// from the reference bench's ranges instead.
sim::Scenario candidate(const Problem& p, std::size_t i, const std::vector<double>& x) {
  sim::Scenario s = p.scenarios[i];
  apply(p.unknowns, x, s.config);
  s.config.montecarlo.randomise = false;
  return s;
}

bool wanted(const std::vector<Role>& roles, Role r) {
  return std::find(roles.begin(), roles.end(), r) != roles.end();
}

}  // namespace

Problem load_problem(const Options& o) {
  Problem p;
  if (!o.start_bench.empty()) sim::load_bench(o.start_bench, p.start);
  p.paper = bicopter::load_paper_results(o.targets);
  p.design = paper_form(design::load_design(o.design));
  try {
    p.figures = paper_figures(p.paper, o.reading);
  } catch (const std::invalid_argument& e) {
    throw bicopter::InputError({{{o.targets, 1, 1}, e.what()}});
  }
  for (const std::string& id : experiments_of(p.figures)) {
    const std::string file = (std::filesystem::path(o.scenarios) / (id + ".toml")).string();
    if (!std::filesystem::is_regular_file(file))
      throw bicopter::InputError(
          {{{file, 1, 1}, "cannot open the scenario of the paper's experiment " + id}});
    p.scenarios.push_back(sim::load_scenario(file, {}, {}, o.start_bench));
  }
  p.unknowns = unknowns(p.start);
  return p;
}

sim::SimConfig bench_at(const Problem& p, const std::vector<double>& x) {
  sim::SimConfig c = p.start;
  apply(p.unknowns, x, c);
  return c;
}

std::vector<Figure> simulate(const Problem& p, const std::vector<double>& x,
                             const std::vector<Role>& roles, int threads) {
  const std::vector<std::string> ids = experiments_of(p.figures);
  std::vector<std::size_t> singles, batches;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    bool needed = false;
    for (const Figure& f : p.figures)
      needed = needed || (f.experiment == ids[i] && wanted(roles, f.role));
    if (!needed) continue;
    (p.scenarios[i].config.montecarlo.trials > 0 ? batches : singles).push_back(i);
  }
  const std::unique_ptr<sim::TskController> controller = controller_for(p.design, bench_at(p, x));
  std::vector<bicopter::ExperimentResult> results(ids.size());
  sim::run_parallel(singles.size(), threads, [&] {
    return [&](std::size_t j) {
      const std::size_t i = singles[j];
      results[i] = bicopter::run_experiment(candidate(p, i, x), *controller, 1);
    };
  });
  for (const std::size_t i : batches)
    results[i] = bicopter::run_experiment(candidate(p, i, x), *controller, threads);

  std::vector<Figure> out = p.figures;
  for (Figure& f : out) {
    if (!wanted(roles, f.role)) continue;
    const std::size_t i =
        static_cast<std::size_t>(std::find(ids.begin(), ids.end(), f.experiment) - ids.begin());
    const bicopter::ExperimentResult& r = results[i];
    f.got = sim::metric_value(r.estimate, f.simulated);
    f.got_spread = r.trials > 0 ? sim::metric_value(r.estimate_spread.std, f.simulated) : 0.0;
  }
  return out;
}

std::vector<double> calibration_residuals(const Problem& p, const std::vector<double>& x,
                                          int threads) {
  std::vector<double> r;
  for (const Figure& f : simulate(p, x, {Role::Calibration}, threads))
    if (f.role == Role::Calibration) r.push_back(f.residual());
  return r;
}

Inference infer(const Problem& p, const Options& o, const fit::Observer& observer) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fit::Parameter> priors;
  for (const Unknown& u : p.unknowns) {
    fit::Parameter q = u.prior;
    q.resolution = 0.005 * (q.upper - q.lower);  // Jacobian differences over 1 % of the range
    priors.push_back(q);
  }
  fit::Stages stages;
  stages.global_algorithm = "GN_CRS2_LM";
  stages.global_evals = 2 * o.budget / 3;
  stages.algorithm = "LN_BOBYQA";
  stages.max_evals = o.budget - stages.global_evals;
  stages.initial_step = 0.05;
  stages.xtol_rel = 1e-3;
  stages.seed = o.seed;
  const fit::ResidualFunction residuals = [&](const std::vector<double>& x) {
    return calibration_residuals(p, x, o.threads);
  };
  Inference out;
  out.fit = fit::least_squares(priors, stages, residuals, observer);
  const std::vector<double>& best = out.fit.minimum.best;
  out.best_cost = out.fit.minimum.best_cost;
  out.bench = bench_at(p, best);
  const std::vector<Role> all = {Role::Calibration, Role::Validation, Role::Shown};
  out.start_figures = simulate(p, out.fit.minimum.start, all, o.threads);
  out.figures = simulate(p, best, all, o.threads);

  for (std::size_t j = 0; j < priors.size(); ++j) {
    ProfilePoint pp;
    pp.name = priors[j].name;
    const double u = fit::to_unit(priors[j], best[j]);
    std::vector<double> x = best;
    x[j] = pp.lower_value = fit::to_value(priors[j], std::max(0.0, u - 0.1));
    pp.lower_cost = fit::sum_of_squares(residuals(x), out.fit.residuals.size());
    x[j] = pp.upper_value = fit::to_value(priors[j], std::min(1.0, u + 0.1));
    pp.upper_cost = fit::sum_of_squares(residuals(x), out.fit.residuals.size());
    out.profile.push_back(pp);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace infer
