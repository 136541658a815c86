// bicopter/report/targets.hpp — pass/miss of a run against the project's targets, computed from the
// numbers.
//
//   tracking     true-angle RMSE, overshoot, |SE| and max |e| each at most its target
//   robustness   max |θd − θ| from the first disturbance on at most the target, and after every
//                disturbance the bar is back: |θd − θ| ≤ return_band over the last return_hold
//                before the next disturbance (or the end of the run)
//   Monte Carlo  every trial converged: |θ| stayed below the hard stop, and |e| < limit over the
//                trial's whole steady window (final_max_abs_error_deg, the last
//                metrics.steady_window_s) on the true angle and on the estimate
// A missing (null/NaN) metric is a miss, never a pass.
#ifndef BICOPTER_REPORT_TARGETS_HPP
#define BICOPTER_REPORT_TARGETS_HPP

#include <string>
#include <vector>

#include "sim/disturbance.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"

namespace bicopter {

struct Targets {
  double tracking_rmse_deg = 0.2049;
  double tracking_overshoot_pct = 2.9;
  double tracking_steady_state_error_deg = 0.415;
  double tracking_max_abs_error_deg = 0.86;
  double robust_max_deviation_deg = 3.81;
  double mc_final_error_deg = 1.0;
  double return_band_deg = 1.0;
  double return_hold_s = 1.0;
};

struct Check {
  std::string criterion;  ///< e.g. "RMSE ≤ 0.2049°"
  double value = 0.0;     ///< what we got (NaN when missing)
  bool pass = false;
};

struct Verdict {
  std::vector<Check> checks;
  bool pass() const noexcept;
  std::string summary() const;  ///< "pass" or "miss: <failed criteria>"
};

/// From the true angle's metrics.
Verdict check_tracking(const sim::Metrics& truth, const Targets& t);

/// The start and end of every disturbance event (forced rotors, torque impulses) in [0, end).
struct Event {
  double start_s, end_s;
};
std::vector<Event> disturbance_events(const sim::DisturbanceSpec& d, double end_s);

Verdict check_robustness(const sim::Trace& trace, const std::vector<Event>& events,
                         const Targets& t);

/// A batch's trials by how they end. A trial converged when it touched no stop and both misses
/// are absent; a miss is final_max_abs_error_deg ≥ limit (or undefined) on that signal.
struct StabilityCount {
  int converged = 0, trials = 0, stop_contacts = 0, true_misses = 0, estimate_misses = 0;
  double window_s = 0.0;  ///< the steady window the misses were judged over
};
/// Per-trial metrics on the true angle and on the estimate (equal length), each trial's hard-stop
/// angle in degrees, and the batch's steady window (metrics.steady_window_s, for the texts).
StabilityCount count_converged(const std::vector<sim::Metrics>& truth,
                               const std::vector<sim::Metrics>& estimate,
                               const std::vector<double>& stop_angle_deg, double window_s,
                               const Targets& t);
Verdict check_monte_carlo(const StabilityCount& c);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_TARGETS_HPP
