// evaluate.cpp — one cost evaluation: load, run the trials in parallel, sum in spec order.
#include "tune/evaluate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "sim/loop.hpp"
#include "sim/metric_fields.hpp"
#include "sim/montecarlo.hpp"
#include "sim/parallel.hpp"
#include "sim/scenario.hpp"
#include "sim/units.hpp"

namespace tune {

namespace {

const double kNaN = std::nan("");

MetricMap metric_map(const sim::Metrics& m) {
  MetricMap out;
  for (const sim::MetricField& f : sim::kMetricFields) {
    const double v = m.*f.member;
    out[f.name] = std::isfinite(v) ? v : kNaN;  // as metrics.json has it: undefined is NaN
  }
  return out;
}

// What one trial needs and leaves: its config and controller in, its metrics out.
struct Job {
  std::size_t scenario = 0;
  sim::SimConfig config;
  std::unique_ptr<sim::Controller> controller;
  MetricMap metrics;
};

double term_value(double m, double weight, double above, double if_nan) {
  if (std::isnan(m)) return weight * if_nan;
  return std::isnan(above) ? weight * m : weight * std::max(0.0, m - above);
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return a == b || std::filesystem::equivalent(a, b, ec);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::string override_for(const std::string& key, double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  std::string v = buf;
  if (v.find_first_of(".eEn") == std::string::npos) v += ".0";
  return key + "=" + v;
}

MetricMap trace_metrics(const sim::Trace& t, double stop_angle_deg, double sample_period_s) {
  double max_abs = 0.0, variation = 0.0;
  int beyond = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double a = std::abs(t.theta_deg[k]);
    max_abs = std::max(max_abs, std::isnan(a) ? HUGE_VAL : a);
    if (!(a < stop_angle_deg)) ++beyond;
    if (k > 0) {
      variation += 0.5 * (std::abs(t.duty_pct[0][k] - t.duty_pct[0][k - 1]) +
                          std::abs(t.duty_pct[1][k] - t.duty_pct[1][k - 1]));
    }
  }
  const double values[] = {max_abs, beyond * sample_period_s,
                           t.size() > 1 ? variation / static_cast<double>(t.size() - 1) : 0.0};
  MetricMap out;
  for (std::size_t i = 0; i < std::size(values); ++i) out[kTraceMetricNames[i]] = values[i];
  return out;
}

Evaluator::Evaluator(const Spec& spec, int threads) : spec_(spec), threads_(threads) {
  for (const ScenarioRef& s : spec_.scenarios) {
    try {
      start_files_.emplace_back(std::in_place, s.path, std::vector{spec_.start_profile},
                                spec_.bench);
    } catch (const bicopter::InputError&) {
      start_files_.emplace_back();
    }
  }
}

sim::Scenario Evaluator::load(std::size_t s, const std::string& profile,
                              const std::vector<std::string>& overrides) const {
  sim::Scenario sc =
      profile == spec_.start_profile && start_files_[s]
          ? start_files_[s]->load(overrides)
          : sim::load_scenario(spec_.scenarios[s].path, overrides, {profile}, spec_.bench);
  if (spec_.designed_model && same_file(sc.model_file, spec_.designed_model_file))
    sc.model = *spec_.designed_model;
  return sc;
}

Evaluation Evaluator::evaluate(const std::vector<double>& x) const {
  std::vector<std::string> overrides;
  for (std::size_t i = 0; i < spec_.parameters.size(); ++i)
    overrides.push_back(override_for(spec_.parameters[i].key, x[i]));
  return run(spec_.start_profile, overrides);
}

Evaluation Evaluator::evaluate_profile(const std::string& profile) const {
  return run(profile, {});
}

Evaluation Evaluator::run(const std::string& profile,
                          const std::vector<std::string>& overrides) const {
  Evaluation e;
  e.scenarios.resize(spec_.scenarios.size());
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < spec_.scenarios.size(); ++s) {
    ScenarioOutcome& out = e.scenarios[s];
    out.name = spec_.scenarios[s].name;
    try {
      const sim::Scenario sc = load(s, profile, overrides);
      const std::unique_ptr<sim::Controller> prototype = sim::make_controller(sc);
      const int trials = sc.config.montecarlo.trials;
      for (int i = 0; i < std::max(trials, 1); ++i) {
        Job j;
        j.scenario = s;
        j.config = trials > 0 ? sim::trial_config(sc.config, i) : sc.config;
        j.controller = prototype->clone();
        jobs.push_back(std::move(j));
      }
    } catch (const bicopter::InputError& err) {
      out.failure = err.diagnostics().front().format();
    }
  }

  const bool estimate = spec_.signal == Signal::Estimate;
  // Jobs 2p and 2p + 1 run in lockstep on one worker (sim::run_trial_pair).
  sim::run_parallel((jobs.size() + 1) / 2, threads_, [&] {
    // Each worker's buffers are reused by its trials; the cost needs no full trace.
    return [&, r = std::array<sim::TrialResult, 2>{}](std::size_t p) mutable {
      const std::size_t first = 2 * p, count = std::min<std::size_t>(2, jobs.size() - first);
      if (count == 2) {
        const sim::SimConfig* configs[2] = {&jobs[first].config, &jobs[first + 1].config};
        sim::Controller* controllers[2] = {jobs[first].controller.get(),
                                           jobs[first + 1].controller.get()};
        const sim::Recording recordings[2] = {sim::Recording::MetricsOnly,
                                              sim::Recording::MetricsOnly};
        sim::TrialResult* results[2] = {&r[0], &r[1]};
        sim::run_trial_pair(configs, controllers, recordings, results);
      } else {
        sim::run_trial(jobs[first].config, *jobs[first].controller, sim::Recording::MetricsOnly,
                       r[0]);
      }
      for (std::size_t l = 0; l < count; ++l) {
        Job& j = jobs[first + l];
        j.metrics = metric_map(estimate ? r[l].estimate : r[l].truth);
        for (auto& [k, v] :
             trace_metrics(r[l].trace, sim::rad_to_deg(j.config.plant.stop_angle_rad),
                           j.config.loop.control_period_s))
          j.metrics[k] = v;
      }
    };
  });

  // Aggregate in job order (= scenario order, trial order): independent of the threads.
  std::vector<int> counts(spec_.scenarios.size(), 0);
  for (const Job& j : jobs) {
    ScenarioOutcome& out = e.scenarios[j.scenario];
    const int n = ++counts[j.scenario];
    for (const auto& metric : j.metrics) {
      const auto& k = metric.first;  // not a structured binding: the lambda below captures it
      const double v = metric.second;
      double& mean = out.metrics[k];
      mean += (v - mean) / n;  // a running mean; a NaN trial makes the mean NaN (undefined)
      // The worst trial per metric; NaN (undefined in some trial) wins, it is the worst.
      auto extreme = [&](MetricMap& m, bool high) {
        auto [it, inserted] = m.emplace(k, v);
        if (inserted || std::isnan(it->second)) return;
        if (std::isnan(v) || (high ? v > it->second : v < it->second)) it->second = v;
      };
      extreme(out.worst_high, true);
      extreme(out.worst_low, false);
    }
  }

  bool failed = false;
  for (std::size_t s = 0; s < spec_.scenarios.size(); ++s) {
    ScenarioOutcome& out = e.scenarios[s];
    if (!out.failure.empty()) {
      failed = true;
      continue;
    }
    const bool in_cost = spec_.scenarios[s].weight > 0.0;  // weight 0: constraints only
    for (const CostTerm& t : spec_.cost)
      if (in_cost) out.cost += term_value(out.metrics.at(t.metric), t.weight, t.above, t.if_nan);
    e.objective += spec_.scenarios[s].weight * out.cost;
    for (const Constraint& c : spec_.constraints) {
      if (!applies(c, out.name)) continue;
      const bool upper = !std::isnan(c.max);
      const double m = upper ? out.worst_high.at(c.metric) : out.worst_low.at(c.metric);
      const double v =
          std::isnan(m) ? c.if_nan : (upper ? std::max(0.0, m - c.max) : std::max(0.0, c.min - m));
      if (v > 0.0) {
        e.penalty += c.penalty * v;
        e.violations.push_back(c.metric + " in " + out.name + ": " + number(m) +
                               (upper ? " > max " + number(c.max) : " < min " + number(c.min)));
      }
    }
  }
  e.feasible = !failed && e.violations.empty();
  e.cost = failed ? kFailureCost : e.objective + e.penalty;
  if (!std::isfinite(e.cost)) e.cost = kFailureCost;
  return e;
}

}  // namespace tune
