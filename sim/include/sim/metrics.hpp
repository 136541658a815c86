// sim/metrics.hpp — tracking and step metrics exactly as docs/plant.md §8 defines them.
//
// Input: samples k = 0..N−1 at the control period Ts, reference r_k and output y_k in degrees,
// e_k = r_k − y_k. Definitions (all on the samples, rectangle rule):
//   error window     samples with t_k ≥ eval_start_s; ITAE's time is measured from eval_start_s
//   RMSE             √(mean e_k²)                           [deg]
//   IAE, ISE, ITAE   Σ|e_k|·Ts, Σe_k²·Ts, Σ(t_k − t_eval)·|e_k|·Ts   [deg·s, deg²·s, deg·s²]
//   max |e|          max_k |e_k|                             [deg]
//   move             the last move: t0 = its start, Δ = θf − θ0 of the reference
//   SE               θf − mean(y over the last steady_window_s), signed; |SE| reported too
//   overshoot        100·max(0, sign(Δ)·(y_peak − θf))/|Δ|, y_peak = extreme y for t ≥ t0
//                    (relative to the final reference, the control-text convention)
//   settling 2 %/5 % first t − t0 after which |y − θf| ≤ δ·|Δ| for every later sample; 0 if
//                    never violated after t0; NaN if the last sample violates
//   rise time        first t at which y reaches θ0 + 0.9Δ minus first t it reaches θ0 + 0.1Δ
//                    (both searched from t0); NaN if not reached
//   max |y|          max_k |y_k| over all samples (hard-stop contact checks)   [deg]
//   final |e|        |e| of the last sample                                      [deg]
//   final max |e|    max_k |e_k| over the last steady_window_s (SE's samples): how the trial
//                    ends — a limit cycle that crosses zero at the last sample still shows [deg]
//   final p-p        max_k e_k − min_k e_k over the same samples: the swing there  [deg]
// Metrics that need a move (overshoot, settling, rise) are NaN when Δ = 0.
//
// Control effort (compute_effort), from the rotor duties u1, u2 [% of the command window] on
// the samples where the controller is in charge (a forced-rotor disturbance's samples, and the
// steps into and out of them, are left out), with the differential command d = u1 − u2:
//   effort variation      Σ_k |u1_k − u1_{k−1}| + |u2_k − u2_{k−1}|                 [%]
//   effort RMS            √(mean d_k²)                                               [%]
//   Δ RMS                 √(mean (d_k − d_{k−1})²), per control period: the chatter  [%]
//   HF share              the share of d's power (mean removed) above kEffortSplitHz, by
//                         Bartlett's method (periodograms of 256-sample segments, the last
//                         zero-padded, summed); 0 when d is constant                [%]
// The effort does not depend on the signal the error metrics use: truth and estimate carry
// the same values.
#ifndef SIM_METRICS_HPP
#define SIM_METRICS_HPP

#include <vector>

namespace sim {

struct MetricsWindow {
  double sample_period_s = 0.02;
  double eval_start_s = 0.0;
  double move_start_s = 0.0;     ///< t0
  double move_from_deg = 0.0;    ///< θ0
  double move_to_deg = 0.0;      ///< θf
  double steady_window_s = 1.0;  ///< W for the steady-state error
};

struct Metrics {
  double rmse_deg = 0;
  double iae_deg_s = 0;
  double ise_deg2_s = 0;
  double itae_deg_s2 = 0;
  double max_abs_error_deg = 0;
  double steady_state_error_deg = 0;         ///< |SE|
  double steady_state_error_signed_deg = 0;  ///< θf − mean(y)
  double overshoot_pct = 0;
  double settling_time_2pct_s = 0;
  double settling_time_5pct_s = 0;
  double rise_time_s = 0;
  double max_abs_angle_deg = 0;
  double final_abs_error_deg = 0;
  double final_max_abs_error_deg = 0;
  double final_peak_to_peak_deg = 0;
  double effort_variation_pct = 0;
  double effort_rms_pct = 0;
  double effort_delta_rms_pct = 0;
  double effort_hf_pct = 0;
};

/// Where the effort's high band starts. The closed loops' bandwidths are 1–3 Hz and the rotors
/// lag 60–90 ms (a 2–3 Hz corner, docs/plant.md §10): command power above 5 Hz hardly moves the
/// bar, it is what the estimate's noise drives through the rate and error terms.
constexpr double kEffortSplitHz = 5.0;

/// t, r and y have equal length; t in seconds from the trial start, r and y in degrees.
Metrics compute_metrics(const std::vector<double>& t_s, const std::vector<double>& r_deg,
                        const std::vector<double>& y_deg, const MetricsWindow& w);

/// Sets m's effort metrics from the duties (equal length) and the forced flags (empty: none).
void compute_effort(const std::vector<double>& u1_pct, const std::vector<double>& u2_pct,
                    const std::vector<int>& forced, double sample_period_s, Metrics& m);
/// Sets to's effort metrics to from's (a trial's truth and estimate share the duties).
void copy_effort(const Metrics& from, Metrics& to) noexcept;

}  // namespace sim

#endif  // SIM_METRICS_HPP
