// tune/evaluate.hpp — the cost of one parameter vector: run every scenario, sum terms, penalise.
//
// cost = Σ_s w_s · Σ_t c_t(m_{s,t})  +  Σ_k Σ_{s ∈ S_k} ρ_k · v_k(m_{s,k})
//   c_t(m) = weight·m, or weight·max(0, m − above);  a NaN metric counts as if_nan
//   v_k(m) = max(0, m − max) or max(0, min − m);     a NaN metric is a violation of if_nan
// A Monte Carlo scenario contributes its trial means to the cost and its worst trial to each
// constraint. Scenarios (and trials) run on worker threads that take indices from a shared
// counter and write into their own slots; the sums are formed in spec order afterwards, so the
// cost is bit-identical for any thread count.
#ifndef TUNE_EVALUATE_HPP
#define TUNE_EVALUATE_HPP

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/trace.hpp"
#include "tune/spec.hpp"

namespace tune {

using MetricMap = std::map<std::string, double>;  ///< metric name → value (NaN when undefined)

struct ScenarioOutcome {
  std::string name;
  MetricMap metrics;                ///< single trial: its metrics; batch: trial means
  MetricMap worst_high, worst_low;  ///< the largest and smallest value over the trials
  double cost = 0.0;                ///< Σ_t c_t, before the scenario's weight
  std::string failure;              ///< why the scenario could not run ("" when it ran)
};

struct Evaluation {
  double cost = 0.0;       ///< objective + penalty (kFailureCost when a scenario failed)
  double objective = 0.0;  ///< the weighted cost terms
  double penalty = 0.0;    ///< the constraint penalties
  bool feasible = true;    ///< no constraint violated, no scenario failed
  std::vector<ScenarioOutcome> scenarios;
  std::vector<std::string> violations;  ///< "metric in scenario: value > max" for each violation
};

/// The cost of a parameter set a scenario cannot even run with (invalid combination, crash).
constexpr double kFailureCost = 1e9;

/// "key=value" with a value that reads back as exactly the same double.
std::string override_for(const std::string& key, double value);

/// The tuner's own metrics, from the trace (the columns a metrics-only trial keeps suffice):
/// max |θ| [deg], time beyond the stops [s] (true angle, sampled at Ts), mean |Δduty| per
/// period over both rotors [%]. They sit beside sim::kMetricFields; max_abs_angle_deg replaces
/// that table's value with the true angle's.
constexpr const char* kTraceMetricNames[] = {"max_abs_angle_deg", "stop_contact_s",
                                             "duty_variation_pct"};
MetricMap trace_metrics(const sim::Trace& t, double stop_angle_deg, double sample_period_s);

class Evaluator {
 public:
  /// threads: worker threads per evaluation (0 = all cores). The scenarios' files are read
  /// here, once, for the evaluations over the start profile.
  Evaluator(const Spec& spec, int threads);

  /// The cost with the parameters set to x (one value per spec parameter) over the start profile.
  Evaluation evaluate(const std::vector<double>& x) const;
  /// The cost of `profile` as it is (no parameter overridden).
  Evaluation evaluate_profile(const std::string& profile) const;

 private:
  Evaluation run(const std::string& profile, const std::vector<std::string>& overrides) const;
  sim::Scenario load(std::size_t scenario, const std::string& profile,
                     const std::vector<std::string>& overrides) const;
  const Spec& spec_;
  int threads_;
  /// Per scenario, its files under the start profile (none when they could not be read:
  /// then every evaluation reads them, and reports why they fail).
  std::vector<std::optional<sim::ScenarioFiles>> start_files_;
};

}  // namespace tune

#endif  // TUNE_EVALUATE_HPP
