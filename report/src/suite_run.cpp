#include "bicopter/report/suite_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "bicopter/diagnostic.hpp"

namespace bicopter {

double median_update_ns(const sim::Controller& prototype, const sim::Trace& tr, double period_s,
                        int repeats) {
  if (tr.size() == 0 || repeats <= 0) return std::numeric_limits<double>::quiet_NaN();
  constexpr double kRad = 3.14159265358979323846 / 180.0;
  std::vector<double> reference(tr.size()), estimate(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) {
    reference[k] = tr.reference_deg[k] * kRad;
    estimate[k] = tr.theta_est_deg[k] * kRad;
  }
  std::unique_ptr<sim::Controller> c = prototype.clone();
  std::vector<double> per_update;
  volatile double sink = 0.0;  // keeps the updates from being optimised away
  for (int r = 0; r < repeats; ++r) {
    c->reset();
    double sum = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < reference.size(); ++k)
      sum += c->update(reference[k], estimate[k], period_s).duty_pct[0];
    const auto stop = std::chrono::steady_clock::now();
    sink = sink + sum;
    per_update.push_back(std::chrono::duration<double, std::nano>(stop - start).count() /
                         static_cast<double>(reference.size()));
  }
  std::sort(per_update.begin(), per_update.end());
  return per_update[per_update.size() / 2];
}

LoadedController load_controller(const std::string& profile, const std::string& root,
                                 const std::vector<ExperimentSpec>& experiments,
                                 const std::vector<std::string>& overrides,
                                 const std::string& bench) {
  if (!std::filesystem::is_regular_file(profile))
    throw bicopter::InputError({{{profile, 1, 1}, "cannot open controller profile"}});
  LoadedController c;
  c.profile = profile;
  c.label = std::filesystem::path(profile).stem().string();
  c.experiments = experiments;
  for (const ExperimentSpec& e : experiments) {
    const std::string file =
        (std::filesystem::path(root) / "scenarios" / (e.id + ".toml")).string();
    c.scenarios.push_back(sim::load_scenario(file, overrides, {profile}, bench));
    c.controllers.push_back(sim::make_controller(c.scenarios.back()));
  }
  if (!c.controllers.empty()) c.kind = c.controllers.front()->name();
  return c;
}

const ExperimentOutcome* SuiteRun::find(const std::string& id) const {
  for (const ExperimentOutcome& o : outcomes) {
    if (o.spec.id == id) return &o;
  }
  return nullptr;
}

namespace {

ExperimentOutcome judge(const ExperimentSpec& spec, const sim::Scenario& s, ExperimentResult r,
                        const Targets& t) {
  ExperimentOutcome o;
  o.spec = spec;
  switch (spec.kind) {
    case ExperimentKind::Step: break;
    case ExperimentKind::Tracking: o.verdict = check_tracking(r.truth, t); break;
    case ExperimentKind::Robustness:
      o.verdict = check_robustness(
          r.trace, disturbance_events(s.config.disturbance, s.config.loop.duration_s), t);
      break;
    case ExperimentKind::MonteCarlo: {
      std::vector<double> stops;
      for (const sim::SimConfig& c : r.batch.configs)
        stops.push_back(c.plant.stop_angle_rad * 180.0 / 3.14159265358979323846);
      o.stability = count_converged(r.batch.truth, r.batch.estimate, stops,
                                    s.config.metrics.steady_window_s, t);
      o.verdict = check_monte_carlo(*o.stability);
      break;
    }
  }
  o.result = std::move(r);
  return o;
}

}  // namespace

SuiteRun run_suite(const LoadedController& c, const Targets& targets, int threads,
                   const std::function<void(const std::string&)>& progress) {
  SuiteRun run;
  run.label = c.label;
  run.profile = c.profile;
  run.kind = c.kind;
  run.update_ns = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < c.experiments.size(); ++i) {
    const sim::Scenario& s = c.scenarios[i];
    run.outcomes.push_back(
        judge(c.experiments[i], s, run_experiment(s, *c.controllers[i], threads), targets));
    if (progress) progress(c.experiments[i].id);
  }
  // Timing last, with no batch threads running, on the first tracking case (else the first).
  if (c.experiments.empty()) return run;
  std::size_t timed = 0;
  while (timed < c.experiments.size() && c.experiments[timed].kind != ExperimentKind::Tracking)
    ++timed;
  if (timed == c.experiments.size()) timed = 0;
  run.update_ns = median_update_ns(*c.controllers[timed], run.outcomes[timed].result.trace,
                                   c.scenarios[timed].config.loop.control_period_s);
  run.timed_on = c.experiments[timed].id;
  return run;
}

}  // namespace bicopter
