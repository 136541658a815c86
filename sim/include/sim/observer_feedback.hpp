// sim/observer_feedback.hpp — the run-time half of the linear baselines (LQR, pole placement):
// a Luenberger observer of the design model's states and u = −K·[θ̂ − r, θ̂', û_f, z].
//
// Per sample k (y = θ̂ from the estimator [deg], r the reference [deg]):
//   predict   x̄_k = Φ·x̂_{k−1} + Γ·u_{k−1}                 (x̂_0 = [y_0, 0, 0])
//   correct   x̂_k = x̄_k + L·(y_k − x̄_k,0)                 current-estimator form: the error
//                                                           decays as (I − L·C)·Φ, C = [1 0 0]
//   law       v_k = −K·[x̂_k,0 − r_k, x̂_k,1 − ṙ_k, x̂_k,2, z_k],  u_k = sat(v_k) (pid_controller.hpp)
//             ṙ_k = (r_k − r_{k−1})/T when reference_rate_feedforward (0 at the first sample),
//             else 0: the rate is then damped absolutely, as with a PID's derivative on y
//   integral  z_{k+1} = z_k + T·(y_k − r_k), skipped while v_k is saturated and the step would
//             push further into it (conditional integration), |z| ≤ integral_limit.
// The observer is fed the saturated u_k (what the rotors were asked for). The integral acts on the
// measurement, so the design model's nominal errors and the rotor asymmetry leave no offset.
#ifndef SIM_OBSERVER_FEEDBACK_HPP
#define SIM_OBSERVER_FEEDBACK_HPP

#include <string>

#include "sim/controller.hpp"
#include "sim/linear_design.hpp"
#include "sim/pid_controller.hpp"

namespace sim {

/// Keys shared by the LQR and pole-placement controllers (under their own prefix).
struct ObserverLawParams {
  double observer_natural_freq_rad_s = 30.0;  ///< observer pole pair (and real pole −ω_o)
  double observer_damping = 0.7;
  double limit_us = 300.0;             ///< bound on the differential pulse
  double integral_limit_deg_s = 30.0;  ///< bound on |z|
  double base_duty_pct[2] = {50.0, 50.0};
  bool reference_rate_feedforward = true;  ///< track ṙ as well as r
};

void validate(const ObserverLawParams& p, Issues& issues, const std::string& prefix);

/// Observer poles in s: the pair (ω_o, ζ_o), plus −ω_o when the lag state is modelled.
std::vector<std::complex<double>> observer_poles(const ObserverLawParams& p, int states);

/// Gains of one design: K over [θ, θ', (u_f,) z] and the observer gain L (current form).
struct LinearGains {
  StateSpace plant;      ///< discrete Φ, Γ of the design model (without the integrator)
  Eigen::RowVectorXd k;  ///< n + 1 entries
  Eigen::VectorXd l;     ///< n entries
};

/// L = (ackermann(Φᵀ, (CΦ)ᵀ, poles))ᵀ; empty when the pair is not observable.
Eigen::VectorXd observer_gain(const StateSpace& plant, const std::vector<std::complex<double>>& z);

class ObserverFeedback {
 public:
  ObserverFeedback() = default;
  ObserverFeedback(const LinearGains& g, const ObserverLawParams& p, const CommandWindow& w);
  void reset() noexcept;
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept;
  ControllerStatus status() const noexcept { return status_; }
  /// The observer's state estimate x̂ after the last update (deg, deg/s, µs).
  double estimate(int i) const noexcept { return x_[i]; }
  double output_us() const noexcept { return u_; }

 private:
  static constexpr int kMax = 3;
  int n_ = 0;
  double phi_[kMax][kMax] = {};
  double gamma_[kMax] = {};
  double l_[kMax] = {};
  double k_[kMax + 1] = {};
  double base_[2] = {50.0, 50.0};
  double integral_limit_ = 0.0;
  bool rate_feedforward_ = true;
  DifferentialRange range_;

  double x_[kMax] = {};
  double z_ = 0.0;
  double u_ = 0.0;
  double previous_r_ = 0.0;
  bool started_ = false;
  ControllerStatus status_;
};

}  // namespace sim

#endif  // SIM_OBSERVER_FEEDBACK_HPP
