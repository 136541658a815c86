// sim/metric_fields.hpp — the one list of metric names: every place that names a metric
// (metrics.json, summary.json, trials.csv, the tuner's cost terms, the report's tables and the
// paper's numbers) looks it up here and reads the sim::Metrics member it points at.
#ifndef SIM_METRIC_FIELDS_HPP
#define SIM_METRIC_FIELDS_HPP

#include <string_view>
#include <vector>

#include "sim/metrics.hpp"

namespace sim {

struct MetricField {
  const char* name;  ///< the key in metrics.json and summary.json, the column in trials.csv
  const char* unit;
  double Metrics::*member;
  const char* description;
};

/// Every metric in file order. "settling_time_s" is the 2 % settling time under the name the
/// paper's tables use; it and "settling_time_2pct_s" read the same member.
constexpr MetricField kMetricFields[] = {
    {"rmse_deg", "deg", &Metrics::rmse_deg, "root-mean-square tracking error"},
    {"iae_deg_s", "deg*s", &Metrics::iae_deg_s, "integral of |e|"},
    {"ise_deg2_s", "deg^2*s", &Metrics::ise_deg2_s, "integral of e^2"},
    {"itae_deg_s2", "deg*s^2", &Metrics::itae_deg_s2, "integral of time times |e|"},
    {"max_abs_error_deg", "deg", &Metrics::max_abs_error_deg, "largest |e|"},
    {"steady_state_error_deg", "deg", &Metrics::steady_state_error_deg,
     "|final reference - mean angle over the steady window|"},
    {"steady_state_error_signed_deg", "deg", &Metrics::steady_state_error_signed_deg,
     "final reference - mean angle over the steady window"},
    {"overshoot_pct", "%", &Metrics::overshoot_pct, "peak beyond the final reference, of the move"},
    {"settling_time_s", "s", &Metrics::settling_time_2pct_s, "2 % settling time of the move"},
    {"settling_time_2pct_s", "s", &Metrics::settling_time_2pct_s, "2 % settling time of the move"},
    {"settling_time_5pct_s", "s", &Metrics::settling_time_5pct_s, "5 % settling time of the move"},
    {"rise_time_s", "s", &Metrics::rise_time_s, "10 % to 90 % rise time of the move"},
    {"max_abs_angle_deg", "deg", &Metrics::max_abs_angle_deg, "largest |angle| (hard stops)"},
    {"final_abs_error_deg", "deg", &Metrics::final_abs_error_deg, "|e| of the last sample"},
    {"final_max_abs_error_deg", "deg", &Metrics::final_max_abs_error_deg,
     "largest |e| over the steady window (the trial's last metrics.steady_window_s)"},
    {"final_peak_to_peak_deg", "deg", &Metrics::final_peak_to_peak_deg,
     "largest e - smallest e over the steady window (the swing at the end)"},
    {"effort_variation_pct", "%", &Metrics::effort_variation_pct,
     "sum of |u1_k - u1_k-1| + |u2_k - u2_k-1| (controller in charge)"},
    {"effort_rms_pct", "%", &Metrics::effort_rms_pct, "RMS of the differential command u1 - u2"},
    {"effort_delta_rms_pct", "%", &Metrics::effort_delta_rms_pct,
     "RMS change of u1 - u2 per control period (chatter)"},
    {"effort_hf_pct", "%", &Metrics::effort_hf_pct,
     "share of the power of u1 - u2 above 5 Hz (mean removed)"},
};

/// The metric called `name`, or nullptr.
const MetricField* find_metric(std::string_view name) noexcept;

/// The metric called `name`; a name missing from the table is a programming error and throws
/// std::logic_error.
const MetricField& metric_field(std::string_view name);

/// m's value of the metric `name` (metric_field(name)).
double metric_value(const Metrics& m, std::string_view name);

/// Every metric's mean and sample standard deviation over a batch, in the Metrics layout
/// (sim::summarise of each member: NaN where no trial has a finite value).
struct MetricsSummary {
  Metrics mean;
  Metrics std;
};
MetricsSummary summarise(const std::vector<Metrics>& trials);

}  // namespace sim

#endif  // SIM_METRIC_FIELDS_HPP
