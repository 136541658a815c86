// sim/output.hpp — the content of what a run leaves on disk: trace.csv, metrics.json,
// trials.csv and the gnuplot script (bicopter/output puts them in place).
#ifndef SIM_OUTPUT_HPP
#define SIM_OUTPUT_HPP

#include <string>

#include <nlohmann/json.hpp>

#include "sim/loop.hpp"
#include "sim/metrics.hpp"
#include "sim/montecarlo.hpp"
#include "sim/trace.hpp"

namespace sim {

/// The CSV text of a trace (header names carry the units).
std::string trace_csv(const Trace& t);
/// One metrics object; NaN becomes null.
nlohmann::json metrics_json(const Metrics& m);
/// metrics.json of a single trial: true-angle keys at the top level, the same under "estimate".
nlohmann::json trial_metrics_json(const Metrics& truth, const Metrics& estimate,
                                  const MetricsWindow& w);
/// metrics.json of a batch: means at the top level, "std", "estimate", "estimate_std", counts.
nlohmann::json batch_metrics_json(const BatchResult& b, const MetricsWindow& w);
/// trials.csv of a batch: trial index, seed, the randomised parameters and every metric.
std::string trials_csv(const BatchResult& b);
/// The gnuplot script that draws angle.*, error.* and commands.* (PNG and SVG) from trace.csv;
/// `title` (from the scenario) cannot run anything (bicopter::output::gnuplot_string).
std::string gnuplot_script(const std::string& title);

}  // namespace sim

#endif  // SIM_OUTPUT_HPP
