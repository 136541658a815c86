// The scenario keys: one line per parameter, edge units in the names (see docs/simulator.md).
#include <string>
#include <utility>

#include "sim/config_fields.hpp"
#include "sim/units.hpp"

namespace sim {

namespace {
constexpr double kDeg = kPi / 180.0;  // file holds degrees, member holds radians

void add_rotor(Fields& f, const std::string& p, RotorParams& r) {
  f.push_back(real_field(p + ".thrust_coeff_n_s2", r.thrust_coeff_n_s2));
  f.push_back(real_field(p + ".max_thrust_n", r.max_thrust_n));
  f.push_back(real_field(p + ".thrust_expo", r.thrust_expo));
  f.push_back(real_field(p + ".start_pulse_us", r.start_pulse_us));
  f.push_back(real_field(p + ".full_pulse_us", r.full_pulse_us));
  f.push_back(real_field(p + ".tau_up_s", r.tau_up_s));
  f.push_back(real_field(p + ".tau_down_s", r.tau_down_s));
}

// The observer, limits and base duties shared by the linear baselines.
void add_law(Fields& f, const std::string& p, ObserverLawParams& l) {
  f.push_back(real_field(p + ".observer_natural_freq_rad_s", l.observer_natural_freq_rad_s));
  f.push_back(real_field(p + ".observer_damping", l.observer_damping));
  f.push_back(real_field(p + ".limit_us", l.limit_us));
  f.push_back(real_field(p + ".integral_limit_deg_s", l.integral_limit_deg_s));
  f.push_back(real_field(p + ".base_duty1_pct", l.base_duty_pct[0]));
  f.push_back(real_field(p + ".base_duty2_pct", l.base_duty_pct[1]));
  f.push_back(boolean_field(p + ".reference_rate_feedforward", l.reference_rate_feedforward));
  f.push_back(real_field(p + ".reference_weight", l.reference_weight));
  f.push_back(real_field(p + ".feedforward_stiffness_scale", l.feedforward_stiffness_scale));
  f.push_back(real_field(p + ".feedforward_damping_scale", l.feedforward_damping_scale));
  f.push_back(real_field(p + ".feedforward_inertia_scale", l.feedforward_inertia_scale));
}

// A pole-placement design's poles and law (the state-feedback baseline, the PDC's near rule).
void add_pole_placement(Fields& f, const std::string& p, StateFeedbackParams& s) {
  f.push_back(real_field(p + ".natural_freq_rad_s", s.natural_freq_rad_s));
  f.push_back(real_field(p + ".damping", s.damping));
  f.push_back(real_field(p + ".lag_pole_rad_s", s.lag_pole_rad_s));
  f.push_back(real_field(p + ".integral_pole_rad_s", s.integral_pole_rad_s));
  add_law(f, p, s.law);
}
}  // namespace

std::string retired_key_hint(const std::string& key) {
  if (key.rfind("command_window.", 0) == 0) {
    return "the command window became the command mapping: set command_mapping.base1_us and "
           "base2_us (each rotor's pulse at 50 %) and command_mapping.authority_us (the swing to "
           "0 % and 100 %); a window low_us..high_us is base (low + high)/2, authority "
           "(high − low)/2";
  }
  return {};
}

// The tables that describe the rig rather than the experiment: a bench file (benches/*.toml)
// sets only these, a scenario may override them.
const std::vector<std::string>& bench_tables() {
  static const std::vector<std::string> tables = {
      "plant", "rotor1", "rotor2", "esc", "command_mapping", "imu", "estimator", "calibration"};
  return tables;
}

bool is_bench_key(const std::string& key) {
  const std::string table = key.substr(0, key.find('.'));
  for (const std::string& t : bench_tables())
    if (t == table) return true;
  return false;
}

Fields config_fields(SimConfig& c) {
  Fields f;
  f.push_back(string_field("name", c.name));
  f.push_back(seed_field("seed", c.seed));

  PlantParams& p = c.plant;
  f.push_back(choice_field<PlantModel>(
      "plant.model", p.model,
      {{"nonlinear", PlantModel::Nonlinear}, {"linear", PlantModel::Linear}}));
  f.push_back(real_field("plant.inertia_kg_m2", p.inertia_kg_m2));
  f.push_back(real_field("plant.arm_m", p.arm_m));
  f.push_back(real_field("plant.restoring_n_m_per_rad", p.restoring_n_m_per_rad));
  f.push_back(real_field("plant.bearing_damping_n_m_s_per_rad", p.bearing_damping_n_m_s_per_rad));
  f.push_back(boolean_field("plant.aero_damping", p.aero_damping));
  f.push_back(real_field("plant.aero_damping_scale", p.aero_damping_scale));
  f.push_back(real_field("plant.heave_factor", p.heave_factor));
  f.push_back(real_field("plant.prop_diameter_m", p.prop_diameter_m));
  f.push_back(real_field("plant.air_density_kg_m3", p.air_density_kg_m3));
  f.push_back(real_field("plant.coulomb_torque_n_m", p.coulomb_torque_n_m));
  f.push_back(real_field("plant.coulomb_smoothing_rad_s", p.coulomb_smoothing_rad_s));
  f.push_back(real_field("plant.stop_angle_deg", p.stop_angle_rad, kDeg));
  f.push_back(real_field("plant.stop_stiffness_n_m_per_rad", p.stop_stiffness_n_m_per_rad));
  f.push_back(real_field("plant.stop_damping_n_m_s_per_rad", p.stop_damping_n_m_s_per_rad));
  f.push_back(real_field("plant.payload_mass_kg", p.payload_mass_kg));
  f.push_back(real_field("plant.payload_position_m", p.payload_position_m));

  add_rotor(f, "rotor1", c.rotor[0]);
  add_rotor(f, "rotor2", c.rotor[1]);

  f.push_back(real_field("esc.frame_rate_hz", c.esc.frame_rate_hz));
  f.push_back(real_field("esc.pulse_quantum_us", c.esc.pulse_quantum_us));
  f.push_back(boolean_field("esc.random_frame_phase", c.esc.random_frame_phase));
  f.push_back(real_field("command_mapping.base1_us", c.mapping.base_us[0]));
  f.push_back(real_field("command_mapping.base2_us", c.mapping.base_us[1]));
  f.push_back(real_field("command_mapping.authority_us", c.mapping.authority_us));

  ImuParams& i = c.imu;
  f.push_back(integer_field("imu.dlpf_cfg", i.dlpf_cfg));
  f.push_back(real_field("imu.gyro_range_dps", i.gyro_range_dps));
  f.push_back(real_field("imu.accel_range_g", i.accel_range_g));
  f.push_back(real_field("imu.gyro_noise_density_dps_rthz", i.gyro_noise_density_dps_rthz));
  f.push_back(real_field("imu.gyro_bias_dps", i.gyro_bias_dps));
  f.push_back(real_field("imu.gyro_bias_walk_dps_rts", i.gyro_bias_walk_dps_rts));
  f.push_back(real_field("imu.accel_noise_density_ug_rthz", i.accel_noise_density_ug_rthz));
  f.push_back(real_field("imu.accel_offset_deg", i.accel_offset_deg));
  f.push_back(real_field("imu.vibration_g_rms", i.vibration_g_rms));
  f.push_back(real_field("imu.vibration_ref_speed_rad_s", i.vibration_ref_speed_rad_s));
  f.push_back(real_field("imu.lever_arm_m", i.lever_arm_m));

  CalibrationParams& cal = c.calibration;
  f.push_back(integer_field("calibration.gyro_samples", cal.gyro_samples));
  f.push_back(real_field("calibration.gyro_spread_dps", cal.gyro_spread_dps));
  f.push_back(integer_field("calibration.level_samples", cal.level_samples));
  f.push_back(real_field("calibration.level_spread_deg", cal.level_spread_deg));
  f.push_back(real_field("calibration.level_hold_deg", cal.level_hold_deg));

  EstimatorParams& e = c.estimator;
  f.push_back(choice_field<EstimatorKind>("estimator.kind", e.kind,
                                          {{"complementary", EstimatorKind::Complementary},
                                           {"kalman", EstimatorKind::Kalman},
                                           {"kalman_bias", EstimatorKind::KalmanBias}}));
  f.push_back(real_field("estimator.alpha", e.alpha));
  f.push_back(real_field("estimator.kalman_gyro_sigma_dps", e.kalman_gyro_sigma_dps));
  f.push_back(real_field("estimator.kalman_accel_sigma_deg", e.kalman_accel_sigma_deg));
  f.push_back(real_field("estimator.kalman_bias_walk_dps_rts", e.kalman_bias_walk_dps_rts));
  f.push_back(
      real_field("estimator.kalman_initial_bias_sigma_dps", e.kalman_initial_bias_sigma_dps));

  LoopParams& l = c.loop;
  f.push_back(real_field("loop.duration_s", l.duration_s));
  f.push_back(real_field("loop.plant_step_s", l.plant_step_s));
  f.push_back(real_field("loop.control_period_s", l.control_period_s));
  f.push_back(real_field("loop.compute_delay_s", l.compute_delay_s));
  f.push_back(real_field("loop.settle_s", l.settle_s));
  f.push_back(real_field("loop.initial_theta_deg", l.initial_theta_rad, kDeg));
  f.push_back(boolean_field("loop.start_rotors_at_base", l.start_rotors_at_base));
  f.push_back(real_field("loop.base_duty1_pct", l.base_duty_pct[0]));
  f.push_back(real_field("loop.base_duty2_pct", l.base_duty_pct[1]));

  f.push_back(real_field("trajectory.initial_deg", c.trajectory.initial_rad, kDeg));

  ControllerSpec& k = c.controller;
  f.push_back(choice_field<ControllerKind>("controller.kind", k.kind,
                                           {{"tsk", ControllerKind::Tsk},
                                            {"pid", ControllerKind::Pid},
                                            {"mamdani", ControllerKind::Mamdani},
                                            {"lqr", ControllerKind::Lqr},
                                            {"state_feedback", ControllerKind::StateFeedback},
                                            {"adaptive_tsk", ControllerKind::AdaptiveTsk},
                                            {"tsk2", ControllerKind::Tsk2},
                                            {"pdc_tsk", ControllerKind::PdcTsk}}));
  f.push_back(string_field("controller.model", k.model_path));
  const std::pair<const char*, double TskTuning::*> tsk_keys[] = {
      {"inner_band_deg", &TskTuning::inner_band_deg},
      {"quick_band_deg", &TskTuning::quick_band_deg},
      {"inner_slope_scale", &TskTuning::inner_slope_scale},
      {"quick_slope_scale", &TskTuning::quick_slope_scale},
      {"outer_slope_scale", &TskTuning::outer_slope_scale},
      {"rate_scale", &TskTuning::rate_scale},
      {"integral_scale", &TskTuning::integral_scale},
      {"rate_filter_s", &TskTuning::rate_filter_s},
      {"feedforward_stiffness_scale", &TskTuning::feedforward_stiffness_scale},
      {"feedforward_damping_scale", &TskTuning::feedforward_damping_scale},
      {"feedforward_inertia_scale", &TskTuning::feedforward_inertia_scale}};
  for (const auto& [name, member] : tsk_keys)
    f.push_back(real_field(std::string("controller.tsk.") + name, k.tsk.*member));
  f.push_back(real_field("controller.pid.kp_us_per_deg", k.pid.kp_us_per_deg));
  f.push_back(real_field("controller.pid.ki_us_per_deg_s", k.pid.ki_us_per_deg_s));
  f.push_back(real_field("controller.pid.kd_us_s_per_deg", k.pid.kd_us_s_per_deg));
  f.push_back(real_field("controller.pid.limit_us", k.pid.limit_us));
  f.push_back(real_field("controller.pid.integral_limit_deg_s", k.pid.integral_limit_deg_s));
  f.push_back(real_field("controller.pid.rate_filter_s", k.pid.rate_filter_s));
  f.push_back(choice_field<AntiWindup>("controller.pid.antiwindup", k.pid.antiwindup,
                                       {{"clamp", AntiWindup::Clamp},
                                        {"backcalc", AntiWindup::BackCalculation},
                                        {"none", AntiWindup::None}}));
  f.push_back(real_field("controller.pid.tracking_time_s", k.pid.tracking_time_s));
  f.push_back(choice_field<DerivativeOn>(
      "controller.pid.derivative_on", k.pid.derivative_on,
      {{"error", DerivativeOn::Error}, {"measurement", DerivativeOn::Measurement}}));
  f.push_back(real_field("controller.pid.base_duty1_pct", k.pid.base_duty_pct[0]));
  f.push_back(real_field("controller.pid.base_duty2_pct", k.pid.base_duty_pct[1]));
  for (const AdaptiveKey& a : kAdaptiveKeys)
    f.push_back(real_field(std::string("controller.adaptive.") + a.name, k.adaptive.*a.member));
  f.push_back(real_field("controller.tsk2.rate_filter_s", k.tsk2.rate_filter_s));
  f.push_back(real_field("controller.tsk2.integral_limit_deg_s", k.tsk2.integral_limit_deg_s));
  f.push_back(real_field("controller.tsk2.integral_band_deg", k.tsk2.integral_band_deg));
  f.push_back(real_field("controller.tsk2.error_gain", k.tsk2_tuning.error_gain));
  f.push_back(real_field("controller.tsk2.rate_gain", k.tsk2_tuning.rate_gain));
  f.push_back(real_field("controller.tsk2.integral_scale", k.tsk2_tuning.integral_scale));
  MamdaniParams& m = k.mamdani;
  f.push_back(real_field("controller.mamdani.error_range_deg", m.error_range_deg));
  f.push_back(real_field("controller.mamdani.rate_range_deg_s", m.rate_range_deg_s));
  f.push_back(real_field("controller.mamdani.output_range_us", m.output_range_us));
  f.push_back(real_field("controller.mamdani.ki_us_per_deg_s", m.ki_us_per_deg_s));
  f.push_back(real_field("controller.mamdani.integral_limit_deg_s", m.integral_limit_deg_s));
  f.push_back(real_field("controller.mamdani.rate_filter_s", m.rate_filter_s));
  f.push_back(real_field("controller.mamdani.base_duty1_pct", m.base_duty_pct[0]));
  f.push_back(real_field("controller.mamdani.base_duty2_pct", m.base_duty_pct[1]));

  LqrParams& q = k.lqr;
  f.push_back(real_field("controller.lqr.q_angle_per_deg2", q.q_angle_per_deg2));
  f.push_back(real_field("controller.lqr.q_rate_s2_per_deg2", q.q_rate_s2_per_deg2));
  f.push_back(real_field("controller.lqr.q_lag_per_us2", q.q_lag_per_us2));
  f.push_back(real_field("controller.lqr.q_integral_per_deg2_s2", q.q_integral_per_deg2_s2));
  f.push_back(real_field("controller.lqr.r_per_us2", q.r_per_us2));
  add_law(f, "controller.lqr", q.law);

  add_pole_placement(f, "controller.state_feedback", k.state_feedback);
  PdcParams& pdc = k.pdc_tsk;
  add_pole_placement(f, "controller.pdc_tsk", pdc.near);
  f.push_back(real_field("controller.pdc_tsk.far_natural_freq_rad_s", pdc.far_natural_freq_rad_s));
  f.push_back(real_field("controller.pdc_tsk.far_damping", pdc.far_damping));
  f.push_back(real_field("controller.pdc_tsk.near_band_deg", pdc.near_band_deg));
  f.push_back(real_field("controller.pdc_tsk.blend_deg", pdc.blend_deg));
  f.push_back(integer_field("controller.pdc_tsk.rules", pdc.rules));

  DesignPlantParams& d = k.design;
  f.push_back(real_field("controller.design.inertia_kg_m2", d.inertia_kg_m2));
  f.push_back(real_field("controller.design.restoring_n_m_per_rad", d.restoring_n_m_per_rad));
  f.push_back(real_field("controller.design.damping_n_m_s_per_rad", d.damping_n_m_s_per_rad));
  f.push_back(real_field("controller.design.torque_gain_n_m_per_us", d.torque_gain_n_m_per_us));
  f.push_back(real_field("controller.design.rotor_lag_s", d.rotor_lag_s));
  f.push_back(boolean_field("controller.design.model_rotor_lag", d.model_rotor_lag));

  ReferenceShaperParams& rs = k.reference_shaper;
  f.push_back(real_field("controller.reference_shaper.max_rate_deg_s", rs.max_rate_deg_s));
  f.push_back(real_field("controller.reference_shaper.max_accel_deg_s2", rs.max_accel_deg_s2));

  f.push_back(real_field("metrics.eval_start_s", c.metrics.eval_start_s));
  f.push_back(real_field("metrics.steady_window_s", c.metrics.steady_window_s));
  f.push_back(integer_field("montecarlo.trials", c.montecarlo.trials));
  f.push_back(boolean_field("montecarlo.randomise", c.montecarlo.randomise));
  f.push_back(integer_field("montecarlo.threads", c.montecarlo.threads));
  return f;
}

}  // namespace sim
