// sim/linear_params.hpp — the scenario keys of the linear baselines (LQR, pole placement):
// plain parameters, so the config holds them without the matrix algebra that designs with them
// (linear_design.hpp, lqr_controller.hpp, state_feedback_controller.hpp).
#ifndef SIM_LINEAR_PARAMS_HPP
#define SIM_LINEAR_PARAMS_HPP

#include <limits>
#include <string>

#include "sim/issue.hpp"

namespace sim {

/// controller.design.*: NaN means "take it from the scenario's nominal plant".
struct DesignPlantParams {
  double inertia_kg_m2 = std::numeric_limits<double>::quiet_NaN();
  double restoring_n_m_per_rad = std::numeric_limits<double>::quiet_NaN();
  double damping_n_m_s_per_rad = std::numeric_limits<double>::quiet_NaN();
  double torque_gain_n_m_per_us = std::numeric_limits<double>::quiet_NaN();
  double rotor_lag_s = std::numeric_limits<double>::quiet_NaN();
  bool model_rotor_lag = true;
};

void validate(const DesignPlantParams& d, Issues& issues,
              const std::string& prefix = "controller.design");

/// Keys shared by the LQR and pole-placement controllers (under their own prefix).
struct ObserverLawParams {
  double observer_natural_freq_rad_s = 30.0;  ///< observer pole pair (and real pole −ω_o)
  double observer_damping = 0.7;
  double limit_us = 300.0;             ///< bound on the differential pulse
  double integral_limit_deg_s = 30.0;  ///< bound on |z|
  double base_duty_pct[2] = {50.0, 50.0};
  bool reference_rate_feedforward = true;  ///< track ṙ as well as r
  double reference_weight = 1.0;           ///< set-point weight b of the angle term, 0–1
  /// The reference feedforward (sim/tsk_feedforward.hpp): scales of the design model's inverse
  /// on k·r, (b + τk)·ṙ and (J + τb)·r̈, as controller.tsk's; 0, the default, is off.
  double feedforward_stiffness_scale = 0.0;
  double feedforward_damping_scale = 0.0;
  double feedforward_inertia_scale = 0.0;
};

void validate(const ObserverLawParams& p, Issues& issues, const std::string& prefix);

struct LqrParams {
  double q_angle_per_deg2 = 1.0;
  double q_rate_s2_per_deg2 = 0.0;
  double q_lag_per_us2 = 0.0;
  double q_integral_per_deg2_s2 = 1.0;
  double r_per_us2 = 0.0025;  ///< Bryson: 1/(20 µs)², the half-width of the simulator's first ±20
                              ///< µs command window
  ObserverLawParams law;
};

void validate(const LqrParams& p, Issues& issues, const std::string& prefix = "controller.lqr");

struct StateFeedbackParams {
  double natural_freq_rad_s = 10.0;
  double damping = 0.8;
  double lag_pole_rad_s = 15.0;
  double integral_pole_rad_s = 3.0;
  ObserverLawParams law;
};

void validate(const StateFeedbackParams& p, Issues& issues,
              const std::string& prefix = "controller.state_feedback");

/// controller.pdc_tsk.*: the TSK of local state-feedback laws (pdc_controller.hpp). Its near
/// rule is the pole-placement design of the state-feedback keys (same names, same defaults);
/// the far rules, which take over as |e| grows past near_band_deg, place their own dominant
/// pair and share the lag, integral and observer poles.
struct PdcParams {
  StateFeedbackParams near;
  double far_natural_freq_rad_s = 10.0;
  double far_damping = 0.8;
  double near_band_deg = 1.0;  ///< |e| up to this: the near rule alone
  double blend_deg = 4.0;      ///< over this width beyond the band, the far rules take over
  int rules = 3;               ///< 3 (far, near, far), or 1: the near rule alone
};

void validate(const PdcParams& p, Issues& issues, const std::string& prefix = "controller.pdc_tsk");

}  // namespace sim

#endif  // SIM_LINEAR_PARAMS_HPP
