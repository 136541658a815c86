// sim/state_feedback_controller.hpp — pole-placement state feedback with integral action (the
// paper's ref. [35] class) on the same design model as the LQR (linear_design.hpp).
//
// Requested continuous poles, mapped to z = exp(s·Ts) and placed by Ackermann's formula on the
// integrator-augmented discrete model: the dominant pair (natural_freq_rad_s, damping), the lag
// mode −lag_pole_rad_s (only when the lag is modelled) and the integral mode −integral_pole_rad_s.
// θ' (and the lagged input) come from the same Luenberger observer (observer_feedback.hpp).
#ifndef SIM_STATE_FEEDBACK_CONTROLLER_HPP
#define SIM_STATE_FEEDBACK_CONTROLLER_HPP

#include <memory>
#include <string>

#include "sim/linear_params.hpp"
#include "sim/observer_feedback.hpp"

namespace sim {

struct StateFeedbackDesign {
  StateSpace augmented;
  std::vector<std::complex<double>> poles;  ///< requested, discrete, in the states' order
  LinearGains gains;
};

std::vector<std::complex<double>> requested_poles(const StateFeedbackParams& p, int plant_states);
StateFeedbackDesign design_state_feedback(const StateFeedbackParams& p, const DesignPlant& plant,
                                          double ts_s, Issues& issues);

class StateFeedbackController final : public Controller {
 public:
  static std::unique_ptr<StateFeedbackController> create(const StateFeedbackParams& p,
                                                         const DesignPlant& plant,
                                                         const CommandMapping& w, double ts_s,
                                                         Issues& issues);
  const char* name() const noexcept override { return "state_feedback"; }
  void reset() noexcept override { law_.reset(); }
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept override {
    return law_.update(reference_rad, measurement_rad, dt_s);
  }
  ControllerStatus status() const noexcept override { return law_.status(); }
  std::unique_ptr<Controller> clone() const override;
  const StateFeedbackDesign& design() const noexcept { return design_; }

 private:
  StateFeedbackController(StateFeedbackDesign d, const ObserverFeedback& law)
      : design_(std::move(d)), law_(law) {}
  StateFeedbackDesign design_;
  ObserverFeedback law_;
};

}  // namespace sim

#endif  // SIM_STATE_FEEDBACK_CONTROLLER_HPP
