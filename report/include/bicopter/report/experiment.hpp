// bicopter/report/experiment.hpp — one scenario (or its Monte Carlo batch) run in-process, and the
// run directory `bicopter run` writes for it (trace.csv, metrics.json, manifest.json, plots).
// Shared by `run`, `reproduce` and `compare` so all three write the same files.
#ifndef BICOPTER_REPORT_EXPERIMENT_HPP
#define BICOPTER_REPORT_EXPERIMENT_HPP

#include <atomic>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/metric_fields.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"

namespace bicopter {

struct ExperimentResult {
  sim::MetricsWindow window;
  sim::Metrics truth;     ///< the trial's metrics, or a batch's means over its trials
  sim::Metrics estimate;  ///< the same on the estimated angle
  sim::MetricsSummary truth_spread, estimate_spread;  ///< a batch's mean and std (batches only)
  sim::Trace trace;                                   ///< the trial, or trial 0 of a batch
  int trials = 0;                                     ///< 0 for a single trial
  sim::BatchResult batch;  ///< per-trial configs and metrics (empty for a single trial)
  double wall_time_s = 0.0;
};

/// metrics.json of a result (the trial or the batch form of sim/output.hpp).
nlohmann::json metrics_json(const ExperimentResult& r);

/// Runs the scenario under `controller` (a batch when montecarlo.trials > 0, on `threads`
/// threads, counting finished trials in `done` when given).
ExperimentResult run_experiment(const sim::Scenario& s, const sim::Controller& controller,
                                int threads, std::atomic<int>* done = nullptr);

/// What produced a run, for manifest.json.
struct Provenance {
  std::vector<std::string> profiles;
  std::vector<std::string> overrides;
  /// How the model was made when it is not the profile's file (reproduce: designed for the
  /// bench, bench_model_json); null otherwise.
  nlohmann::json model_design = nullptr;
};

nlohmann::json manifest_json(const sim::Scenario& s, const Provenance& p, int trials,
                             double seconds);

/// Writes trace.csv, metrics.json, manifest.json, plot.gp (and trials.csv for a batch) into the
/// output directory `dir` under construction; renders the gnuplot figures when `plots`, returning
/// false with a message if gnuplot is missing (the other files are written regardless) and
/// throwing bicopter::output::ToolError if it fails.
bool write_run_files(const std::string& dir, const sim::Scenario& s, const ExperimentResult& r,
                     const Provenance& p, bool plots, std::string& plot_message);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_EXPERIMENT_HPP
