// core/params.hpp — the run-time parameters and their valid ranges, in one place.
//
// `set NAME VALUE` on the link goes through set_param(), which refuses unknown names, values
// outside the range (NaN included) and, while the motors run, parameters marked disarmed-only.
// Compile-time configuration (loop period, pins) lives in firmware/esp32/src/config.hpp.
#ifndef FW_CORE_PARAMS_HPP
#define FW_CORE_PARAMS_HPP

#include <cstddef>

#include "control/adaptive_tsk_law.hpp"
#include "control/mamdani_law.hpp"
#include "control/pid.hpp"
#include "control/tsk2_law.hpp"
#include "core/ident_mode.hpp"
#include "core/result.hpp"

namespace fw {

struct Params {
  float alpha = 0.98f;            // complementary filter weight
  float angle_limit_deg = 35.0f;  // failsafe: |theta| beyond this cuts the motors
  float arm_level_deg = 5.0f;     // arming needs |theta| below this
  float link_timeout_s = 0.5f;    // failsafe while a trajectory runs without valid commands
  float link_loss_s = 2.0f;       // armed and holding without valid commands: land, disarm
  float controller = 0.0f;        // ControllerKind (core/controller_kind.hpp)
  // The PID, in the simulator's units and with its defaults (control/pid.hpp; a tuned
  // controllers/pid.toml maps key for key, see pid_params()).
  float kp = 6.0f, ki = 3.0f, kd = 1.2f;                    // µs/°, µs/(°·s), µs·s/°
  float pid_limit_us = 300.0f, pid_integral_limit = 30.0f;  // |u| bound, |∫e| bound [deg·s]
  float pid_filter_s = 0.0f;                                // derivative filter Tf
  float pid_antiwindup = 0.0f;                              // 0 clamp, 1 backcalc, 2 none
  float pid_tracking_s = 0.6f;                              // Tt of back-calculation
  float pid_d_on = 0.0f;                                    // derivative on 0 error, 1 measurement
  float pid_base1_pct = 50.0f, pid_base2_pct = 50.0f;       // base duties
  // The Mamdani baseline, in the simulator's units and with its defaults (control/mamdani_law.hpp;
  // controllers/mamdani.toml maps key for key, see mamdani_params()).
  float mam_error_range_deg = 20.0f, mam_rate_range_deg_s = 100.0f, mam_output_range_us = 120.0f;
  float mam_ki = 5.0f, mam_integral_limit = 30.0f, mam_filter_s = 0.0f;
  float mam_base1_pct = 50.0f, mam_base2_pct = 50.0f;
  // The adaptive TSK's adaptation, in the simulator's units and with its defaults
  // (control/adaptive_tsk_law.hpp; controllers/adaptive_tsk.toml maps key for key).
  float ad_gain = 0.5f, ad_lambda = 2.0f, ad_dead_zone = 0.5f, ad_leakage = 1.0f;
  float ad_lo_pct = -15.0f, ad_hi_pct = 15.0f, ad_filter_s = 0.5f;
  float ad_ff_angle = 0.005f, ad_ff_rate = 0.005f, ad_ff_accel = 0.005f;  // the reference regressor
  // The TSK's reference feedforward weights (%/deg, %/(deg/s), %/(deg/s²); control/tsk_law.hpp),
  // which `bicopter firmware` resolves from a profile's controller.tsk.feedforward_* scales.
  float tsk_ff_angle = 0.0f, tsk_ff_rate = 0.0f, tsk_ff_accel = 0.0f;
  // The reference shaper of every law (control/reference_shaper.hpp,
  // [controller.reference_shaper]): acceleration and rate bounds [°/s², °/s], 0 = off / unbounded.
  float shaper_accel_deg_s2 = 0.0f, shaper_rate_deg_s = 0.0f;
  // The two-input TSK's signals, with controllers/tsk2.toml's values ([controller.tsk2]).
  float t2_filter_s = 0.0f, t2_integral_limit = 20.0f, t2_integral_band = 1e9f;
  // The command mapping (control::PulseMap, the simulator's [command_mapping]): 50 % is a
  // rotor's base pulse, 0 %/100 % base ∓ authority; min/max are hard limits on every pulse.
  float pulse_base1_us = 1300.0f, pulse_base2_us = 1300.0f, authority_us = 40.0f;
  float pulse_min_us = 1260.0f, pulse_max_us = 1340.0f;
  float stuck_cycles = 10.0f;  // identical raw IMU samples in a row that count as stuck
  float accel_min_g = 0.3f, accel_max_g = 2.5f;  // plausible |a| band
  // `ident start` (core/ident_mode.hpp): signal 0 steps, 1 PRBS, 2 chirp.
  float ident_signal = 2.0f;
  float ident_amplitude_pct = 5.0f, ident_duration_s = 20.0f;  // ± differential duty, length
  float ident_prbs_bit_s = 0.1f, ident_step_s = 2.0f;          // a PRBS bit, a step's hold
  float ident_chirp_f0_hz = 0.1f, ident_chirp_f1_hz = 5.0f;    // the sweep
  float ident_angle_band_deg = 15.0f;  // |theta − trim| that ends the manoeuvre
  float ident_rate_limit_dps = 150.0f;
};

struct ParamInfo {
  const char* name;
  float Params::*field;
  float min, max;
  bool disarmed_only;
};

/// The table of settable parameters (name, field, range, disarmed-only).
const ParamInfo* param_table(std::size_t& count) noexcept;
const ParamInfo* find_param(const char* name) noexcept;

/// Sets a parameter if the name exists, the value is in range and the state allows it; also
/// refuses combinations that break an invariant (pulse_min_us >= pulse_max_us).
Result set_param(Params& p, const char* name, float value, bool armed) noexcept;

/// Reads a parameter of the table: its row in param_table() and its value; UnknownParam for a
/// name the table does not hold (nothing written then).
Result get_param(const Params& p, const char* name, std::size_t& index, float& value) noexcept;

/// The PID law's parameters from the run-time ones (the enumerations are whole numbers).
control::PidParams<float> pid_params(const Params& p) noexcept;
/// The Mamdani law's parameters from the run-time ones.
control::MamdaniParams<float> mamdani_params(const Params& p) noexcept;
/// The adaptive TSK's adaptation settings from the run-time ones.
control::AdaptiveSettings<float> adaptive_settings(const Params& p) noexcept;

/// The TSK's reference feedforward weights from the run-time ones.
void tsk_feedforward(const Params& p, float (&w)[3]) noexcept;

/// The two-input TSK's signal settings from the run-time ones, its fallback the engine's (the
/// default's without one).
control::TskSettings<float> tsk2_settings(const Params& p,
                                          const control::Tsk2Engine<float>* engine) noexcept;

// The inverses of the five above: the run-time parameters that give a law these settings (in
// any scalar; a build for a simulator profile starts from them, `bicopter firmware`). They set
// the fields as they are: set_param() checks the ranges.
/// The reference shaper's bounds (in any scalar; degrees, as the profile's keys).
template <typename T>
void set_reference_shaper(Params& p, T max_rate_deg_s, T max_accel_deg_s2) noexcept {
  p.shaper_rate_deg_s = static_cast<float>(max_rate_deg_s);
  p.shaper_accel_deg_s2 = static_cast<float>(max_accel_deg_s2);
}
template <typename T>
void set_pid_params(Params& p, const control::PidParams<T>& q) noexcept {
  p.kp = static_cast<float>(q.kp_us_per_deg);
  p.ki = static_cast<float>(q.ki_us_per_deg_s);
  p.kd = static_cast<float>(q.kd_us_s_per_deg);
  p.pid_limit_us = static_cast<float>(q.limit_us);
  p.pid_integral_limit = static_cast<float>(q.integral_limit_deg_s);
  p.pid_filter_s = static_cast<float>(q.rate_filter_s);
  p.pid_antiwindup = static_cast<float>(static_cast<int>(q.antiwindup));
  p.pid_tracking_s = static_cast<float>(q.tracking_time_s);
  p.pid_d_on = static_cast<float>(static_cast<int>(q.derivative_on));
  p.pid_base1_pct = static_cast<float>(q.base_duty_pct[0]);
  p.pid_base2_pct = static_cast<float>(q.base_duty_pct[1]);
}
template <typename T>
void set_mamdani_params(Params& p, const control::MamdaniParams<T>& q) noexcept {
  p.mam_error_range_deg = static_cast<float>(q.error_range_deg);
  p.mam_rate_range_deg_s = static_cast<float>(q.rate_range_deg_s);
  p.mam_output_range_us = static_cast<float>(q.output_range_us);
  p.mam_ki = static_cast<float>(q.ki_us_per_deg_s);
  p.mam_integral_limit = static_cast<float>(q.integral_limit_deg_s);
  p.mam_filter_s = static_cast<float>(q.rate_filter_s);
  p.mam_base1_pct = static_cast<float>(q.base_duty_pct[0]);
  p.mam_base2_pct = static_cast<float>(q.base_duty_pct[1]);
}
template <typename T>
void set_adaptive_settings(Params& p, const control::AdaptiveSettings<T>& a) noexcept {
  p.ad_gain = static_cast<float>(a.gain_pct_per_deg);
  p.ad_lambda = static_cast<float>(a.lambda_per_s);
  p.ad_dead_zone = static_cast<float>(a.dead_zone_deg_s);
  p.ad_leakage = static_cast<float>(a.leakage_per_s);
  p.ad_lo_pct = static_cast<float>(a.lo_pct);
  p.ad_hi_pct = static_cast<float>(a.hi_pct);
  p.ad_filter_s = static_cast<float>(a.filter_s);
  p.ad_ff_angle = static_cast<float>(a.ff_angle_gain);
  p.ad_ff_rate = static_cast<float>(a.ff_rate_gain);
  p.ad_ff_accel = static_cast<float>(a.ff_accel_gain);
}
template <typename T>
void set_tsk_feedforward(Params& p, const T (&w)[3]) noexcept {
  p.tsk_ff_angle = static_cast<float>(w[0]);
  p.tsk_ff_rate = static_cast<float>(w[1]);
  p.tsk_ff_accel = static_cast<float>(w[2]);
}
/// The two-input TSK's signals (its fallback is the engine's, not a parameter).
template <typename T>
void set_tsk2_signals(Params& p, T rate_filter_s, T integral_limit_deg_s,
                      T integral_band_deg) noexcept {
  p.t2_filter_s = static_cast<float>(rate_filter_s);
  p.t2_integral_limit = static_cast<float>(integral_limit_deg_s);
  p.t2_integral_band = static_cast<float>(integral_band_deg);
}

/// The identification manoeuvre with `signal` and the ident_* parameters (`ident start` takes
/// the signal from ident_signal too).
IdentRequest ident_request(const Params& p, IdentSignal signal) noexcept;

}  // namespace fw

#endif  // FW_CORE_PARAMS_HPP
