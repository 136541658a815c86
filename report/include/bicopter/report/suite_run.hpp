// bicopter/report/suite_run.hpp — one controller through the whole suite: load every scenario under
// its profile (all input checked before anything runs), run them, and judge each run against the
// targets. Also the comparison figure that is not in metrics.json: the measured cost of one
// controller update.
#ifndef BICOPTER_REPORT_SUITE_RUN_HPP
#define BICOPTER_REPORT_SUITE_RUN_HPP

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bicopter/report/experiment.hpp"
#include "bicopter/report/suite.hpp"
#include "bicopter/report/targets.hpp"

namespace bicopter {

/// Median over `repeats` passes of the wall-clock time of one update() [ns], measured on this
/// host by replaying the (reference, estimate) sequence of `trace` through a fresh copy.
double median_update_ns(const sim::Controller& prototype, const sim::Trace& trace, double period_s,
                        int repeats = 21);

/// A controller profile with every suite scenario loaded under it.
struct LoadedController {
  std::string label;    ///< the profile's file name without .toml
  std::string profile;  ///< the profile path as given
  std::string kind;     ///< the controller's name(): "tsk", "pid", ...
  std::vector<ExperimentSpec> experiments;
  std::vector<sim::Scenario> scenarios;
  std::vector<std::unique_ptr<sim::Controller>> controllers;
};

/// Loads `root`/scenarios/<id>.toml for each experiment on the bench file `bench` ("" = the
/// reference bench) with `profile` and then `overrides` applied. Throws bicopter::InputError.
LoadedController load_controller(const std::string& profile, const std::string& root,
                                 const std::vector<ExperimentSpec>& experiments,
                                 const std::vector<std::string>& overrides = {},
                                 const std::string& bench = "");

struct ExperimentOutcome {
  ExperimentSpec spec;
  ExperimentResult result;
  Verdict verdict;                          ///< empty for experiments without a target (the step)
  std::optional<StabilityCount> stability;  ///< Monte Carlo batches
};

struct SuiteRun {
  std::string label, profile, kind;
  std::vector<ExperimentOutcome> outcomes;
  double update_ns = 0.0;  ///< median_update_ns (NaN when nothing ran)
  std::string timed_on;    ///< the experiment whose sequence was replayed
  const ExperimentOutcome* find(const std::string& id) const;
};

/// Runs every loaded experiment; `progress` (may be empty) is called after each one.
SuiteRun run_suite(const LoadedController& c, const Targets& targets, int threads,
                   const std::function<void(const std::string&)>& progress);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_SUITE_RUN_HPP
