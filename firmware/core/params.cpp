#include "params.hpp"

#include <cstring>

#include "core/controller_kind.hpp"

namespace fw {
namespace {

constexpr ParamInfo kParams[] = {
    {"alpha", &Params::alpha, 0.8f, 0.999f, false},
    {"angle_limit_deg", &Params::angle_limit_deg, 5.0f, 60.0f, false},
    {"arm_level_deg", &Params::arm_level_deg, 0.5f, 15.0f, false},
    {"link_timeout_s", &Params::link_timeout_s, 0.1f, 5.0f, false},
    {"link_loss_s", &Params::link_loss_s, 0.5f, 30.0f, false},
    {"ctrl", &Params::controller, 0.0f, static_cast<float>(kControllerKinds - 1), true},
    // Positive, and at most 100 µs/° (2.5 windows per degree): the simulator accepts ±1e4, the
    // rig refuses a sign slip or a typo that would slam the rotors.
    {"kp", &Params::kp, 0.0f, 100.0f, false},
    {"ki", &Params::ki, 0.0f, 100.0f, false},
    {"kd", &Params::kd, 0.0f, 50.0f, false},
    {"pid_limit_us", &Params::pid_limit_us, 0.0f, 1000.0f, false},
    {"pid_integral_limit", &Params::pid_integral_limit, 0.0f, 1e4f, false},
    {"pid_filter_s", &Params::pid_filter_s, 0.0f, 1.0f, false},
    {"pid_antiwindup", &Params::pid_antiwindup, 0.0f, 2.0f, false},
    {"pid_tracking_s", &Params::pid_tracking_s, 1e-3f, 100.0f, false},
    {"pid_d_on", &Params::pid_d_on, 0.0f, 1.0f, false},
    {"pid_base1_pct", &Params::pid_base1_pct, 0.0f, 100.0f, false},
    {"pid_base2_pct", &Params::pid_base2_pct, 0.0f, 100.0f, false},
    // The simulator's ranges (sim/src/mamdani_controller.cpp); the rule base is rebuilt on a
    // change, so only while disarmed.
    {"mam_error_range_deg", &Params::mam_error_range_deg, 0.01f, 90.0f, true},
    {"mam_rate_range_deg_s", &Params::mam_rate_range_deg_s, 0.01f, 2000.0f, true},
    {"mam_output_range_us", &Params::mam_output_range_us, 0.01f, 1000.0f, true},
    {"mam_ki", &Params::mam_ki, 0.0f, 1e4f, true},
    {"mam_integral_limit", &Params::mam_integral_limit, 0.0f, 1e4f, true},
    {"mam_filter_s", &Params::mam_filter_s, 0.0f, 1.0f, true},
    {"mam_base1_pct", &Params::mam_base1_pct, 0.0f, 100.0f, true},
    {"mam_base2_pct", &Params::mam_base2_pct, 0.0f, 100.0f, true},
    // The simulator's ranges (control::valid(AdaptiveSettings)); the box must hold 0.
    {"ad_gain", &Params::ad_gain, 0.0f, 1e3f, false},
    {"ad_lambda", &Params::ad_lambda, 0.0f, 1e3f, false},
    {"ad_dead_zone", &Params::ad_dead_zone, 0.0f, 1e4f, false},
    {"ad_leakage", &Params::ad_leakage, 0.0f, 1e3f, false},
    {"ad_lo_pct", &Params::ad_lo_pct, -100.0f, 0.0f, false},
    {"ad_hi_pct", &Params::ad_hi_pct, 0.0f, 100.0f, false},
    {"ad_filter_s", &Params::ad_filter_s, 0.0f, 100.0f, false},
    {"ad_ff_angle", &Params::ad_ff_angle, 0.0f, 1e3f, false},
    {"ad_ff_rate", &Params::ad_ff_rate, 0.0f, 1e3f, false},
    {"ad_ff_accel", &Params::ad_ff_accel, 0.0f, 1e3f, false},
    // Weights, not gains: the stiffness term may be negative (a bar that tips away from level).
    {"tsk_ff_angle", &Params::tsk_ff_angle, -100.0f, 100.0f, false},
    {"tsk_ff_rate", &Params::tsk_ff_rate, -100.0f, 100.0f, false},
    {"tsk_ff_accel", &Params::tsk_ff_accel, -100.0f, 100.0f, false},
    // The simulator's ranges (sim/src/shaped_controller.cpp).
    {"shaper_accel_deg_s2", &Params::shaper_accel_deg_s2, 0.0f, 1e5f, false},
    {"shaper_rate_deg_s", &Params::shaper_rate_deg_s, 0.0f, 1e4f, false},
    // The two-input TSK's signals (sim/src/tsk2_controller.cpp's ranges); its rules are the
    // generated engine's.
    {"t2_filter_s", &Params::t2_filter_s, 0.0f, 1.0f, true},
    {"t2_integral_limit", &Params::t2_integral_limit, 0.0f, 1e4f, true},
    {"t2_integral_band", &Params::t2_integral_band, 0.0f, 1e9f, true},
    {"pulse_base1_us", &Params::pulse_base1_us, 1000.0f, 1500.0f, true},
    {"pulse_base2_us", &Params::pulse_base2_us, 1000.0f, 1500.0f, true},
    {"authority_us", &Params::authority_us, 1.0f, 500.0f, true},
    {"pulse_min_us", &Params::pulse_min_us, 1000.0f, 1300.0f, true},
    {"pulse_max_us", &Params::pulse_max_us, 1100.0f, 2000.0f, true},
    {"stuck_cycles", &Params::stuck_cycles, 2.0f, 250.0f, false},
    // The identification manoeuvre; the upper bounds are its hard limits (core/ident_mode.hpp).
    {"ident_signal", &Params::ident_signal, 0.0f, 2.0f, false},
    {"ident_amplitude_pct", &Params::ident_amplitude_pct, 0.1f, kIdentMaxAmplitudePct, false},
    {"ident_duration_s", &Params::ident_duration_s, 1.0f, kIdentMaxDurationS, false},
    {"ident_prbs_bit_s", &Params::ident_prbs_bit_s, 0.02f, kIdentMaxHoldS, false},
    {"ident_step_s", &Params::ident_step_s, 0.02f, kIdentMaxHoldS, false},
    {"ident_chirp_f0_hz", &Params::ident_chirp_f0_hz, 0.01f, kIdentMaxFrequencyHz, false},
    {"ident_chirp_f1_hz", &Params::ident_chirp_f1_hz, 0.01f, kIdentMaxFrequencyHz, false},
    {"ident_angle_band_deg", &Params::ident_angle_band_deg, 1.0f, 45.0f, false},
    {"ident_rate_limit_dps", &Params::ident_rate_limit_dps, 10.0f, 500.0f, false},
};

}  // namespace

const ParamInfo* param_table(std::size_t& count) noexcept {
  count = sizeof(kParams) / sizeof(kParams[0]);
  return kParams;
}

const ParamInfo* find_param(const char* name) noexcept {
  for (const ParamInfo& p : kParams) {
    if (std::strcmp(p.name, name) == 0) return &p;
  }
  return nullptr;
}

Result set_param(Params& p, const char* name, float value, bool armed) noexcept {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) return Result::UnknownParam;
  if (!(value >= info->min && value <= info->max)) return Result::OutOfRange;  // NaN too
  if (armed && info->disarmed_only) return Result::WrongState;
  const bool enumeration = info->field == &Params::controller ||
                           info->field == &Params::pid_antiwindup ||
                           info->field == &Params::pid_d_on || info->field == &Params::ident_signal;
  if (enumeration && value != static_cast<float>(static_cast<int>(value))) {
    return Result::OutOfRange;  // an enumeration, not a dial
  }
  Params next = p;
  next.*(info->field) = value;
  if (!(next.pulse_min_us < next.pulse_max_us)) return Result::OutOfRange;
  p = next;
  return Result::Ok;
}

Result get_param(const Params& p, const char* name, std::size_t& index, float& value) noexcept {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) return Result::UnknownParam;
  index = static_cast<std::size_t>(info - kParams);
  value = p.*(info->field);
  return Result::Ok;
}

control::PidParams<float> pid_params(const Params& p) noexcept {
  // In control::PidParams' member order.
  return {p.kp,
          p.ki,
          p.kd,
          p.pid_limit_us,
          p.pid_integral_limit,
          p.pid_filter_s,
          static_cast<control::AntiWindup>(static_cast<int>(p.pid_antiwindup)),
          p.pid_tracking_s,
          static_cast<control::DerivativeOn>(static_cast<int>(p.pid_d_on)),
          {p.pid_base1_pct, p.pid_base2_pct}};
}

IdentRequest ident_request(const Params& p, IdentSignal signal) noexcept {
  IdentRequest r;
  r.signal = signal;
  r.amplitude_pct = p.ident_amplitude_pct;
  r.duration_s = p.ident_duration_s;
  r.hold_s = r.signal == IdentSignal::Prbs ? p.ident_prbs_bit_s : p.ident_step_s;
  r.f0_hz = p.ident_chirp_f0_hz;
  r.f1_hz = p.ident_chirp_f1_hz;
  r.angle_band_deg = p.ident_angle_band_deg;
  r.rate_limit_dps = p.ident_rate_limit_dps;
  return r;
}

control::MamdaniParams<float> mamdani_params(const Params& p) noexcept {
  control::MamdaniParams<float> q;
  q.error_range_deg = p.mam_error_range_deg;
  q.rate_range_deg_s = p.mam_rate_range_deg_s;
  q.output_range_us = p.mam_output_range_us;
  q.ki_us_per_deg_s = p.mam_ki;
  q.integral_limit_deg_s = p.mam_integral_limit;
  q.rate_filter_s = p.mam_filter_s;
  q.base_duty_pct[0] = p.mam_base1_pct;
  q.base_duty_pct[1] = p.mam_base2_pct;
  return q;
}

control::AdaptiveSettings<float> adaptive_settings(const Params& p) noexcept {
  // In control::AdaptiveSettings' member order.
  return {p.ad_gain,   p.ad_lambda,   p.ad_dead_zone, p.ad_leakage, p.ad_lo_pct,
          p.ad_hi_pct, p.ad_filter_s, p.ad_ff_angle,  p.ad_ff_rate, p.ad_ff_accel};
}

void tsk_feedforward(const Params& p, float (&w)[3]) noexcept {
  w[0] = p.tsk_ff_angle;
  w[1] = p.tsk_ff_rate;
  w[2] = p.tsk_ff_accel;
}

control::TskSettings<float> tsk2_settings(const Params& p,
                                          const control::Tsk2Engine<float>* engine) noexcept {
  control::TskSettings<float> s;
  s.rate_filter_s = p.t2_filter_s;
  s.integral_limit_deg_s = p.t2_integral_limit;
  s.integral_band_deg = p.t2_integral_band;
  for (std::size_t j = 0; engine != nullptr && j < control::kRotors && j < engine->num_outputs();
       ++j)
    s.fallback_pct[j] = engine->output(static_cast<tsk::Index>(j)).fallback;
  return s;
}

}  // namespace fw
