// sim/observer_feedback.hpp — the run-time half of the linear baselines (LQR, pole placement):
// the observer-based state feedback of control/state_feedback.hpp, fed with a design's gains.
// The design (Φ, Γ, K, L) is computed here on the desktop; the law runs them unchanged.
#ifndef SIM_OBSERVER_FEEDBACK_HPP
#define SIM_OBSERVER_FEEDBACK_HPP

#include <string>

#include "control/state_feedback.hpp"
#include "sim/controller.hpp"
#include "sim/linear_design.hpp"
#include "sim/pid_controller.hpp"

namespace sim {

/// Observer poles in s: the pair (ω_o, ζ_o), plus −ω_o when the lag state is modelled.
std::vector<std::complex<double>> observer_poles(const ObserverLawParams& p, int states);

/// Gains of one design: K over [θ, θ', (u_f,) z], the observer gain L (current form), the
/// reference feedforward's weights over (r, ṙ, r̈) [µs per deg, deg/s, deg/s²] and the lag
/// state's reference over them (control/state_feedback.hpp).
struct LinearGains {
  StateSpace plant;      ///< discrete Φ, Γ of the design model (without the integrator)
  Eigen::RowVectorXd k;  ///< n + 1 entries
  Eigen::VectorXd l;     ///< n entries
  double feedforward_us[3] = {0.0, 0.0, 0.0};
  double lag_reference_us[3] = {0.0, 0.0, 0.0};
};

/// g's feedforward: the design model's inverse (sim/tsk_feedforward.hpp) times p's scales, and
/// the lag state's reference, the same inverse without the lag (0 when the design has none).
void reference_feedforward(const ObserverLawParams& p, const DesignPlant& plant, LinearGains& g);

/// L = (ackermann(Φᵀ, (CΦ)ᵀ, poles))ᵀ; empty when the pair is not observable.
Eigen::VectorXd observer_gain(const StateSpace& plant, const std::vector<std::complex<double>>& z);

/// The run-time law's parameters for a design (what the firmware would be given, too).
control::StateFeedbackParams<double> state_feedback_law(const LinearGains& g,
                                                        const ObserverLawParams& p);

/// The error signals the observer-based laws report: r − θ̂, the estimated error rate −θ̂' (the
/// reference rate is not in it) and −z.
inline LawSignals observer_signals(const control::StateFeedback<double>& law) noexcept {
  return {law.error_deg(), -law.estimate(1), -law.integral_deg_s()};
}

class ObserverFeedback {
 public:
  ObserverFeedback() = default;
  ObserverFeedback(const LinearGains& g, const ObserverLawParams& p, const CommandMapping& w);
  void reset() noexcept;
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept;
  ControllerStatus status() const noexcept { return status_; }
  /// The observer's state estimate x̂ after the last update (deg, deg/s, µs).
  double estimate(int i) const noexcept { return law_.estimate(i); }
  double output_us() const noexcept { return law_.output_us(); }

 private:
  control::StateFeedback<double> law_;
  ControllerStatus status_;
};

}  // namespace sim

#endif  // SIM_OBSERVER_FEEDBACK_HPP
